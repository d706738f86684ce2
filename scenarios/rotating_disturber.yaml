# Baseline heavy rack on its umbilical, excited only by an onboard fan: a
# rotating imbalance on the rack (Appendix C; thesis Figs. 13-14, onboard force
# -> rack acceleration).  No station input.
name: rotating_disturber
description: >-
  SIM_BSLN rack, full umbilical, a 2 kg fan rotor at the upper corner r_p spinning
  at 10 Hz (600 rpm), imbalance from the Appendix C rule.
duration: 100 s             # ~100 s vibration window (Sec. 7.1)

orbit:
  altitude: 400 km          # circular, n ~ 1.1e-3 rad/s (Sec. 4.1)
  eccentricity: 0


integrator:
  method: encke             # linear part and the known inputs' (station motion, loads, fans) response exact,
  max_step: 500 ms          # the small rest of the dynamics sampled once per macro step (1.5e-5 ug from the reference)

output:
  rate: 100 Hz              # 10 samples per revolution at 10 Hz
  accelerations: interpolated   # the integrator's own y' (encke: A y + B w + the rest's quadratic)

station:
  mode: prescribed          # predetermined station motion, here none (Sec. 7.3)
  mass: 4.0e5 kg            # ~500 x the rack (Sec. 6.1)
  inertia:
    diagonal: [1.02e8, 0.91e8, 1.64e8]   # not from the thesis (docs/thesis-numbers.md)
    unit: kg*m^2
  attitude: [-2 deg, -3 deg, 1 deg]      # illustrative TEA within 3.5 deg (Sec. 4.4)

racks:
  - name: rack
    mass: 54.916 slug       # SIM_BSLN.m (Appendix B / F)
    inertia:                # SIM_BSLN.m (Appendix B / F)
      value:
        - [183,        -0.0076831,  0.11565]
        - [-0.0076831, 194.99,     -7.1478]
        - [0.11565,    -7.1478,     81.279]
      unit: slug*ft^2
    position: [0 m, 3.0 m, 1.5 m]        # illustrative, within 12 m of the station CM (Sec. 7.1)

umbilicals:
  - name: umbilical
    rack: rack
    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]            # K_tr (Appendix B)
    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]  # K_tor (Appendix B)
    point: [-0.363 ft, -0.342 ft, -2.42 ft]                             # centroid d (Appendix B)
    damping_ratio: 0.015    # Appendix D
    preload: spring

disturbers:
  - name: fan
    body: rack
    position: [1.75 ft, 1.59 ft, 3.17 ft]  # onboard disturber location r_p (Appendix B / F)
    axis: [0, 0, 1]
    rotor_mass: 2 kg        # illustrative small fan rotor
    rotor_radius: 0.1 m     # illustrative
    # imbalance_mass / eccentricity absent: Appendix C rule, m_p = 0.5 % of the
    # rotor mass (0.01 kg), e = 0.5 % of the radius (0.5 mm); force m_p e W^2 = 0.0197 N.
    # Speed: a real fan may run at 1800 rpm (30 Hz); 10 Hz (600 rpm) keeps the
    # run cheap (fewer steps per second) and is still far above the umbilical
    # modes (0.07-0.5 Hz, Sec. 8.2), in the -40 dB/decade region of Fig. 13.
    speed: 600 rpm          # = 10 Hz (rev/s) = 62.83 rad/s
    # The fan runs at full speed from t = 0 (an abrupt start). To keep its start-up
    # transient out of the analysis window, spin it up smoothly instead:
    #   start: 5 s            # at rest until then
    #   ramp: 10 s            # C2 rise of the speed from 0 (docs/model.md 7.4)

points:
  - name: experiment        # science point at r_p (Appendix B / F)
    body: rack
    position: [1.75 ft, 1.59 ft, 3.17 ft]
