# A flexible station: the free rigid station with all orbital terms plus 24
# structural modes (0.13-3.4 Hz, damping 0.5-2 %), two racks on it (rack_a with
# the ARIS controller as in baseline_aris.yaml, rack_b passive on its
# umbilical), an exercise-like periodic force on the exercise-device node and a
# pump's rotating imbalance on the truss.  `arisim terms` adds station_feedback
# (two-way minus one-way coupling: the thesis's Sec. 7.1 assumption (a), the
# station's local motion unaffected by the rack) and station_local_rigidity
# (per-node minus rigid-patch interface: assumption (b), the station locally
# rigid at the connection points).  Each rack's umbilical and each of rack_a's
# eight ARIS actuators attach at their own node on the rack's bay, so the two
# interfaces differ: per_node moves each attachment with its node, rigid_patch
# moves all of a rack's attachments with its bay centre (racks[].station_node).
#
# The modal set (station_modes.h5, or station_modes.csv with the nodes below) is
# ILLUSTRATIVE, NOT ISS DATA.  scripts/make_station_modes.py built it: a free-free
# finite-element frame (a 100 m truss of beam elements along y with a solar-array
# wing at each end, crossed by a 70 m chain of module beam elements along x;
# lumped masses and rotary inertias, 345 t), with a rack bay at each rack site: a
# 1 m x 2 m grid of 3 x 3 nodes (light aluminium tube beams, 40 kg per node) on
# four standoffs to the module, deliberately soft so that its first local modes
# (2.5 and 2.9 Hz) lie in the band and the station's motion differs across a
# rack's footprint.  Solved for its modes, the six rigid-body modes removed, the
# first 24 elastic modes kept (the 20 global modes and two local modes of each
# bay) and mass-normalised (orthonormal in the model's mass matrix to 3e-15),
# damping 0.5 % rising to 2 % with frequency; shapes at each rack's bay centre,
# its umbilical's attachment and rack_a's eight actuator lower ends (the pushrod
# ends of the SIM_BSLN ARIS geometry), an exercise-device site and a pump site
# (docs/station-modes-format.md).  station.mass and station.inertia are the same
# model's, about its centre of mass.
name: flexible_station
description: >-
  Illustrative flexible station (24 modes, 0.13-3.4 Hz, with soft rack bays) carrying the SIM_BSLN heavy
  rack with ARIS (rack_a) and a passive SIM_BSLN rack (rack_b), driven by an
  exercise-like 1.2 Hz periodic force with three harmonics and a 40 Hz pump imbalance.
duration: 100 s             # ~100 s window of interest for vibration (Sec. 5.2, 7.1: 0.01 Hz)

orbit:
  altitude: 400 km          # circular orbit, n ~ 1.1e-3 rad/s (Sec. 4.1)
  eccentricity: 0           # circular (the equilibrium assumes a circular orbit)

# encke: the model's linear part (the stiff ARIS loop, the station modes) and
# the loads' linear response advanced exactly at every sample, the small rest
# of the full nonlinear model (every term on) sampled once per macro step.
# The loads on nodes turn with the node, a product of the motion and the 40 Hz
# pump force that stays in the rest: 20 ms keeps it at 6e-6 ug from the dopri5
# 1e-12 reference (50 ms: 3.8e-4 ug) (docs/performance.md, "Encke integration").
integrator:
  method: encke             # linear part and the known inputs' (station motion, loads, fans) response exact,
  max_step: 20 ms           # the small rest of the dynamics sampled once per macro step (6e-6 ug; node loads turn with the node)

output:
  rate: 200 Hz              # resolves the 40 Hz pump (Nyquist 100 Hz) and the 3.6 Hz top exercise harmonic
  accelerations: interpolated   # the integrator's own y' (encke: A y + B w + the rest's quadratic)

station:
  mode: flexible            # the free rigid station (all orbital terms, attitude control) plus the modes
  coupling: two_way         # the racks' reaction drives the modes
  interface: per_node       # each attachment moves with its own node
  mass: 344720 kg           # the finite-element model's mass (scripts/make_station_modes.py)
  inertia:                  # the same model's inertia about its CM, station axes
    value:
      - [2.76904e8, -3957.74, -1.16242e6]
      - [-3957.74, 8.69664e7, 0.403125]
      - [-1.16242e6, 0.403125, 3.50474e8]
    unit: kg*m^2
  attitude: [-2 deg, -3 deg, 1 deg]   # illustrative TEA (body 1-2-3 angles LVLH->station) within 3.5 deg (Sec. 4.1)
  attitude_control:         # a slow PD attitude hold (as two_aris_racks.yaml), far below the first mode
    kp: [1e4 N*m/rad, 1e4 N*m/rad, 1e4 N*m/rad]
    kd: [1.4e6 N*m*s/rad, 1.4e6 N*m*s/rad, 1.4e6 N*m*s/rad]
  modes: {file: station_modes.h5}     # nodes and modes (illustrative, see the header)

racks:
  - name: rack_a
    mass: 54.916 slug       # M_R = 801.4 kg, SIM_BSLN.m (Appendix B / F)
    inertia:                # I_R about the rack CM, rack axes, SIM_BSLN.m (Appendix B / F)
      value:
        - [183,        -0.0076831,  0.11565]
        - [-0.0076831, 194.99,     -7.1478]
        - [0.11565,    -7.1478,     81.279]
      unit: slug*ft^2
    # rack CM from the station CM, station axes: the umbilical centroid (point
    # below) sits at node umbilical_a [7.880 m, -1.100 m, 1.580 m]
    position: [7.99079 m, -0.996 m, 2.31745 m]
    station_node: rack_site_a         # the bay centre: rigid_patch moves every attachment of the rack with it
    aris:
      enabled: true         # the ARIS controller (docs/aris.md, thesis Sec. 8.3), as in baseline_aris.yaml
      loop_gain: 1          # production/robust loop gain [-] (App. F)
      target_frequency: 1.4 rad/s   # stiffness-compensation target omega (App. F)
      passive_stiffness: true       # actuator flex-joint stiffness K_act at the CM (App. F)
      # the lower (pushrod) end of actuator j sits on node aris_a_j of the bay (per_node)
      actuator_nodes: [aris_a_1, aris_a_2, aris_a_3, aris_a_4, aris_a_5, aris_a_6, aris_a_7, aris_a_8]
  - name: rack_b
    mass: 54.916 slug       # the same rack, passive (Appendix B / F)
    inertia:
      value:
        - [183,        -0.0076831,  0.11565]
        - [-0.0076831, 194.99,     -7.1478]
        - [0.11565,    -7.1478,     81.279]
      unit: slug*ft^2
    # the umbilical centroid at node umbilical_b [17.880 m, 1.100 m, 1.580 m]
    position: [17.9908 m, 1.204 m, 2.31745 m]
    station_node: rack_site_b         # the bay centre

umbilicals:
  - name: umbilical_a
    rack: rack_a
    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]            # K_tr, full umbilical set (Appendix B)
    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]  # K_tor (Appendix B)
    point: [-0.363 ft, -0.342 ft, -2.42 ft]                             # centroid d from the rack CM (Appendix B)
    damping_ratio: 0.015    # zeta for every mode [-] (Appendix D)
    preload: spring         # springs pre-stretched against the quasi-steady loads (Sec. 4.1)
    station_node: umbilical_a   # its station side: the bay's utility panel (per_node)
  - name: umbilical_b
    rack: rack_b
    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]            # the same umbilical set
    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]
    point: [-0.363 ft, -0.342 ft, -2.42 ft]
    damping_ratio: 0.015    # [-]
    preload: spring
    station_node: umbilical_b

disturbers:
  - name: pump              # illustrative coolant pump on the starboard truss: a rotating imbalance
    body: station
    node: pump
    axis: [0, 1, 0]         # spin axis, station axes (unit)
    speed: 40 Hz            # revolutions per second: 2400 rpm
    imbalance_mass: 0.005 kg            # 5 g at 1 mm: 0.32 N at 40 Hz (m e Omega^2)
    eccentricity: 1 mm
    model: force            # the prescribed rotating force (no rotor body)
    ramp: 5 s               # spin-up from rest (C2 envelope)

disturbances:
  forces:
    - name: exercise        # illustrative crew exercise on an isolated treadmill: footfalls at 1.2 Hz
      body: station
      node: exercise
      direction: [0, 0, 1]  # along the deck normal, station axes
      shape: harmonics
      frequency: 1.2 Hz     # fundamental; harmonic k at k x 1.2 Hz
      harmonics:
        - {amplitude: 40 N, phase: 0 rad}
        - {amplitude: 15 N, phase: 0.6 rad}
        - {amplitude: 5 N, phase: 1.3 rad}
      start: 0 s
      ramp: 5 s             # C2 rise of the amplitude

points:
  - name: experiment        # science point at the upper corner r_p of rack_a (Appendix B / F)
    body: rack_a
    position: [1.75 ft, 1.59 ft, 3.17 ft]
  - name: experiment_b      # the same corner of the passive rack
    body: rack_b
    position: [1.75 ft, 1.59 ft, 3.17 ft]
  - name: site_a            # the station structure at rack_a's bay centre (what the rack is mounted on)
    body: station
    node: rack_site_a
