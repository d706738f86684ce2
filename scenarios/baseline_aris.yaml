# Baseline heavy rack with the ARIS active isolation on (docs/aris.md Sec. 5):
# baseline_passive.yaml plus the thesis's production/robust ARIS controller
# (74 continuous states in the Simbody model, actuator forces along the 8
# pushrods) and the actuators' passive flex-joint stiffness.  Compare with the
# thesis's Sec. 8.3 closed loop (Figs. 15-17).
# Numbers cite the thesis (section / appendix); sources: docs/references.md.
name: baseline_aris
description: >-
  SIM_BSLN heavy rack on the full umbilical set with the ARIS controller,
  station prescribed at an illustrative TEA, 0.1 ug station sine at 0.1 Hz along x.
duration: 100 s             # ~100 s window of interest for vibration (Sec. 5.2, 7.1: 0.01 Hz)

orbit:
  altitude: 400 km          # circular orbit, ~6.78e6 m radius, n ~ 1.1e-3 rad/s (Sec. 4.1)
  eccentricity: 0           # circular (the equilibrium assumes a circular orbit, Sec. 4.1)

# The closed loop is stiff (filter poles near 250 rad/s) and slow. encke advances
# the model's linear part and the station sine's linear response exactly at every
# sample and samples only the small rest of the full nonlinear model (every term
# on) once per macro step: 1.6e-10 ug from the dopri5 1e-12 reference in 100 s
# (CVODE BDF at 1e-8: 1.8e-6 ug); in the fan-speed study built on this scenario
# its worst band ratios are within 2e-6 of a dopri5 1e-11 sweep, CVODE's within
# 4.6e-3 (docs/performance.md, "Encke integration").  With a sampled controller
# (aris.controller.sample_rate) use dopri5: docs/aris.md 6.4.
integrator:
  method: encke             # linear part and the known inputs' (station motion, loads, fans) response exact,
  max_step: 1 s             # the small rest of the dynamics sampled once per macro step

output:
  rate: 100 Hz              # resolves the 0.07-0.5 Hz resonances and the 20 Hz damping knee (Sec. 8.2)
  accelerations: interpolated   # the integrator's own y' (encke: A y + B w + the rest's quadratic)

station:
  mode: prescribed          # station is a predetermined motion (mass ratio >= 500, Sec. 7.3)
  mass: 4.0e5 kg            # ~500 x the rack, 400,000 kg (Sec. 6.1)
  inertia:                  # typical station inertia, principal axes (not from the thesis: docs/thesis-numbers.md)
    diagonal: [1.02e8, 0.91e8, 1.64e8]
    unit: kg*m^2
  # Illustrative torque equilibrium attitude (not from the thesis): body 1-2-3
  # angles L->S, within the thesis's 3.5 deg attitude band (Sec. 4.4).
  attitude: [-2 deg, -3 deg, 1 deg]

racks:
  - name: rack
    mass: 54.916 slug       # M_R, SIM_BSLN.m (Appendix B / F)
    inertia:                # I_R about the rack CM, rack axes, SIM_BSLN.m (Appendix B / F)
      value:
        - [183,        -0.0076831,  0.11565]
        - [-0.0076831, 194.99,     -7.1478]
        - [0.11565,    -7.1478,     81.279]
      unit: slug*ft^2
    # Illustrative location of the rack CM from the station CM, station axes
    # (not from the thesis; racks lie within ~40 ft = 12 m of the CM, Sec. 7.1).
    position: [0 m, 3.0 m, 1.5 m]

umbilicals:
  - name: umbilical
    rack: rack
    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]       # K_tr, full umbilical set (Appendix B)
    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]  # K_tor (Appendix B)
    point: [-0.363 ft, -0.342 ft, -2.42 ft]  # centroid d from the rack CM (Appendix B, Sec. 7.3)
    damping_ratio: 0.015    # zeta for every mode, C from the modes of M^-1 K (Appendix D)
    preload: spring         # springs pre-stretched against the quasi-steady loads (Sec. 4.1)

disturbances:
  station:
    sines:
      # Illustrative station vibration at the interface (Sec. 7.3 applies station
      # motion there): 0.1 ug, 0.1 Hz, along x -- below the 1 ug low-frequency
      # requirement (Fig. 2, Sec. 2.2) and near the first resonance band (Sec. 8.2).
      - kind: translation
        axis: [1, 0, 0]
        amplitude: 0.1 ug
        frequency: 0.1 Hz

points:
  - name: experiment        # science point at the upper corner r_p (Appendix B / F)
    body: rack
    position: [1.75 ft, 1.59 ft, 3.17 ft]

aris:
  enabled: true             # the ARIS controller on the rack (docs/aris.md, thesis Sec. 8.3)
  rack: rack
  loop_gain: 1              # production/robust loop gain (App. F)
  target_frequency: 1.4 rad/s   # stiffness-compensation target omega (App. F) [read]
  passive_stiffness: true   # actuator flex-joint stiffness K_act at the CM (App. F)
