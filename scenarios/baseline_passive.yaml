# Baseline heavy rack, passive (umbilical only), driven by a small station
# vibration.  Reproduces the setting of the thesis's Figs. 12-14 (Sec. 8.2):
# the rack on its umbilical alone, station motion applied at the interface.
# Numbers cite the thesis (section / appendix); sources: docs/references.md.
name: baseline_passive
description: >-
  SIM_BSLN heavy rack on the full umbilical set, passive, station prescribed at
  an illustrative TEA, 0.1 ug station sine at 0.1 Hz along x.
duration: 100 s             # ~100 s window of interest for vibration (Sec. 5.2, 7.1: 0.01 Hz)

orbit:
  altitude: 400 km          # circular orbit, ~6.78e6 m radius, n ~ 1.1e-3 rad/s (Sec. 4.1)
  eccentricity: 0           # circular (the equilibrium assumes a circular orbit, Sec. 4.1)

integrator:
  method: encke             # linear part and the known inputs' (station motion, loads, fans) response exact,
  max_step: 250 ms          # the small rest of the dynamics sampled once per macro step (9e-9 ug from the reference)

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
