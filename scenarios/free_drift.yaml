# Free drift: the baseline rack released near the station with no umbilical,
# drifting under the orbital terms (tidal gravity, centripetal, Coriolis --
# the terms the thesis drops or treats as DC, Sec. 7.1-7.2) for one orbit.
name: free_drift
description: >-
  SIM_BSLN rack without umbilicals, small initial velocity, one 400 km orbit.
# One orbit at 400 km: T = 2 pi sqrt(a^3/mu), a = 6378.137 + 400 km,
# mu = 3.986004418e14 m^3/s^2 -> 5553.6 s (the thesis's ~5,400 s orbit, Sec. 7.1).
duration: 5554 s

orbit:
  altitude: 400 km          # Sec. 4.1
  eccentricity: 0

integrator:
  method: encke             # linear part and the known inputs' (station motion, loads, fans) response exact,
  max_step: 60 s            # the small rest of the dynamics sampled once per macro step (2e-9 ug from the reference)

output:
  rate: 1 Hz                # orbit-rate motion (n ~ 1.1e-3 rad/s)
  accelerations: interpolated   # the integrator's own y' (encke: A y + B w + the rest's quadratic)

station:
  mode: prescribed          # Sec. 7.3
  mass: 4.0e5 kg            # ~500 x the rack (Sec. 6.1)
  inertia:
    diagonal: [1.02e8, 0.91e8, 1.64e8]   # not from the thesis (docs/thesis-numbers.md)
    unit: kg*m^2
  attitude: [-2 deg, -3 deg, 1 deg]      # illustrative TEA within 3.5 deg (Sec. 4.4)

racks:
  - name: rack
    mass: 54.916 slug       # SIM_BSLN.m (Appendix B / F)
    inertia:
      value:
        - [183,        -0.0076831,  0.11565]
        - [-0.0076831, 194.99,     -7.1478]
        - [0.11565,    -7.1478,     81.279]
      unit: slug*ft^2
    position: [0 m, 3.0 m, 1.5 m]        # illustrative, within 12 m (Sec. 7.1)
    # Illustrative release velocity relative to LVLH, rack axes: 1 mm/s along
    # x, 0.5 mm/s along z -- Coriolis 2 n v ~ 2.3e-6 m/s^2 ~ 0.23 ug.
    initial_velocity: [0.001 m/s, 0 m/s, 0.0005 m/s]

umbilicals: []              # no umbilical: the rack floats free

points:
  - name: experiment        # r_p (Appendix B / F)
    body: rack
    position: [1.75 ft, 1.59 ft, 3.17 ft]
