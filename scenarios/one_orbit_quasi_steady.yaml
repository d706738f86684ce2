# One full orbit of the quasi-steady environment: the baseline rack on its
# umbilical, no vibration input, with station drag and an eccentric reference
# orbit.  Compare the rack's and the science point's mean
# specific force with the <= 1 ug quasi-steady requirement (docs/references.md) and
# with the thesis's 1.2e-7 g0 per metre of separation from the CM (Sec. 7.1 (b)).
name: one_orbit_quasi_steady
description: >-
  SIM_BSLN heavy rack, full umbilicals, passive; 0.2 N station drag (illustrative),
  e = 0.001 (the thesis's value, Sec. 7.1), one orbit at 400 km.
duration: 5554 s            # one orbit at 400 km altitude (2 pi sqrt(a^3/mu) = 5553.6 s)

orbit:
  altitude: 400 km
  eccentricity: 0.001       # Sec. 7.1 (b): e ~ 0.001
  true_anomaly: 0 deg       # start at perigee

integrator:
  method: encke             # linear part and the known inputs' (station motion, loads, fans) response exact,
  max_step: 5 s             # the small rest of the dynamics sampled once per macro step (1e-7 ug from the reference)

output:
  rate: 1 Hz                # quasi-steady: below 0.5 Hz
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
  # Illustrative aerodynamic drag on the station, against the along-track
  # direction (x): 0.2 N on 4e5 kg is 5e-7 m/s^2, about 0.05 ug.  The rack,
  # inside the station, feels it only through the umbilical.
  external_force: [-0.2 N, 0 N, 0 N]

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

points:
  - name: experiment        # science point at the upper corner r_p (Appendix B / F)
    body: rack
    position: [1.75 ft, 1.59 ft, 3.17 ft]
