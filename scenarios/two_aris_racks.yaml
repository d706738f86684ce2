# Two ARIS-isolated racks on a free station, each with a fan running on it.
#
# What it shows: every rack may carry its own ARIS controller (racks[i].aris,
# the same keys as a top-level aris: block, without rack:).  Here two copies of
# the baseline heavy rack (baseline_aris.yaml) sit on either side of the station
# centre, each on the full umbilical set, each isolated by the thesis's
# production/robust ARIS controller, and each shaken by its own small fan
# (rotating_disturber.yaml).  The station is a free body under a slow PD
# attitude hold (station_disturber.yaml), so a rack's fan and actuators push on
# the station and the station's motion reaches the other rack: the two racks
# are coupled, weakly, through the station's 4e5 kg and 1e8 kg m^2.
#
# Try:
#   arisim run scenarios/two_aris_racks.yaml              (checks both loops first)
#   arisim modes scenarios/two_aris_racks.yaml --model full --rack rack_b
#   arisim freqresp scenarios/two_aris_racks.yaml --model full --rack rack_a \
#       --input station.accel.x --output rack.accel.x
# modes and freqresp answer for the rack named by --rack, with the other rack's
# ARIS loop closed too.  The HDF5 output keeps each controller's datasets in
# /aris/RACK (docs/aris.md, "Several ARIS racks").
# Numbers cite the thesis (section / appendix) as in baseline_aris.yaml.
name: two_aris_racks
description: >-
  Two SIM_BSLN heavy racks, each on the full umbilical set with its own ARIS
  controller and a 2 kg fan (10 Hz on rack_a, 15 Hz on rack_b), on a free
  station under PD attitude hold.
duration: 100 s             # ~100 s: one period of the lowest vibratory frequency, 0.01 Hz (Sec. 5.2, 7.1)

orbit:
  altitude: 400 km          # circular orbit, n ~ 1.1e-3 rad/s (Sec. 4.1)
  eccentricity: 0           # circular (the equilibrium assumes a circular orbit)

# The closed loops are stiff (filter poles near 250 rad/s) and the fans turn
# at 10 and 15 Hz. encke advances the model's linear part and the fans' linear
# response (their imbalance as cos and sin of the known rotor angle) exactly
# at every sample and samples only the small rest of the full nonlinear model
# (every term on) once per macro step: 1.8e-6 ug from the dopri5 1e-12
# reference (docs/performance.md, "Encke integration").
integrator:
  method: encke             # linear part and the known inputs' (station motion, loads, fans) response exact,
  max_step: 1 s             # the small rest of the dynamics sampled once per macro step (1.8e-6 ug from the reference)

output:
  rate: 100 Hz              # 10 samples per revolution of the 10 Hz fan, resolves the 0.07-0.5 Hz rack modes
  accelerations: interpolated   # the integrator's own y' (encke: A y + B w + the rest's quadratic)

station:
  mode: free                # the station is a body in this run, moved by the racks it carries
  mass: 4.0e5 kg            # ~500 x the rack, 400,000 kg (Sec. 6.1)
  inertia:                  # typical station inertia, principal axes (not from the thesis: docs/thesis-numbers.md)
    diagonal: [1.02e8, 0.91e8, 1.64e8]
    unit: kg*m^2
  attitude: [-2 deg, -3 deg, 1 deg]   # illustrative TEA (body 1-2-3 angles LVLH->station) within 3.5 deg (Sec. 4.1)
  # Illustrative PD attitude hold (as station_disturber.yaml): w_n = sqrt(kp/I)
  # ~ 0.01 rad/s, zeta ~ 0.55-0.73, far below the fans and the rack modes.
  attitude_control:
    kp: [1e4 N*m/rad, 1e4 N*m/rad, 1e4 N*m/rad]
    kd: [1.4e6 N*m*s/rad, 1.4e6 N*m*s/rad, 1.4e6 N*m*s/rad]

racks:
  - name: rack_a
    mass: 54.916 slug       # M_R = 801.4 kg, SIM_BSLN.m (Appendix B / F)
    inertia:                # I_R about the rack CM, rack axes, SIM_BSLN.m (Appendix B / F)
      value:
        - [183,        -0.0076831,  0.11565]
        - [-0.0076831, 194.99,     -7.1478]
        - [0.11565,    -7.1478,     81.279]
      unit: slug*ft^2
    position: [0 m, 3.0 m, 1.5 m]     # rack CM from the station CM, station axes (illustrative, within 12 m, Sec. 2)
    aris:
      enabled: true         # this rack's ARIS controller (docs/aris.md, thesis Sec. 8.3)
      loop_gain: 1          # production/robust loop gain [-] (App. F)
      target_frequency: 1.4 rad/s   # stiffness-compensation target omega (App. F)
      passive_stiffness: true       # actuator flex-joint stiffness K_act at the CM (App. F)
  - name: rack_b
    mass: 54.916 slug       # the same rack (Appendix B / F)
    inertia:
      value:
        - [183,        -0.0076831,  0.11565]
        - [-0.0076831, 194.99,     -7.1478]
        - [0.11565,    -7.1478,     81.279]
      unit: slug*ft^2
    position: [0 m, -3.0 m, 1.5 m]    # mirror of rack_a across the station's x-z plane [m]
    aris:
      enabled: true         # its own controller, the same settings
      loop_gain: 1          # [-]
      target_frequency: 1.4 rad/s
      passive_stiffness: true

umbilicals:
  - name: umbilical_a
    rack: rack_a
    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]            # K_tr, full umbilical set (Appendix B)
    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]  # K_tor (Appendix B)
    point: [-0.363 ft, -0.342 ft, -2.42 ft]                             # centroid d from the rack CM (Appendix B)
    damping_ratio: 0.015    # zeta for every mode [-] (Appendix D)
    preload: spring         # springs pre-stretched against the quasi-steady loads (Sec. 4.1)
  - name: umbilical_b
    rack: rack_b
    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]            # the same umbilical set
    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]
    point: [-0.363 ft, -0.342 ft, -2.42 ft]
    damping_ratio: 0.015    # [-]
    preload: spring

disturbers:
  - name: fan_a
    body: rack_a
    position: [1.75 ft, 1.59 ft, 3.17 ft]  # at the upper corner r_p, rack axes from the rack CM (Appendix B / F)
    axis: [0, 0, 1]         # spin axis, rack axes (unit)
    rotor_mass: 2 kg        # illustrative small fan rotor
    rotor_radius: 0.1 m     # illustrative; Appendix C: m_p = 10 g at e = 0.5 mm -> m_p e W^2 = 0.02 N at 10 Hz
    speed: 600 rpm          # = 10 Hz (rev/s) = 62.83 rad/s
  - name: fan_b
    body: rack_b
    position: [1.75 ft, 1.59 ft, 3.17 ft]  # the same corner of rack_b
    axis: [0, 0, 1]
    rotor_mass: 2 kg
    rotor_radius: 0.1 m     # m_p e W^2 = 0.044 N at 15 Hz
    speed: 900 rpm          # = 15 Hz (rev/s) = 94.25 rad/s: the two fans are told apart by frequency

points:
  - name: experiment_a      # science point at r_p of rack_a (Appendix B / F)
    body: rack_a
    position: [1.75 ft, 1.59 ft, 3.17 ft]
  - name: experiment_b
    body: rack_b
    position: [1.75 ft, 1.59 ft, 3.17 ft]
