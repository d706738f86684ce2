# Station-side rotating machine (centrifuge- or AAA-fan-like, Sec. 4.1; an
# "off-board" source, Sec. 3.1) on a free station under slow attitude control, with the
# baseline rack on its umbilical.  Disturbance reaches the rack through the
# station motion only.
name: station_disturber
description: >-
  Free station (PD attitude hold) carrying a 50 kg rotor at 3 Hz; SIM_BSLN rack on
  the full umbilical.
duration: 100 s             # vibration window (Sec. 7.1)

orbit:
  altitude: 400 km          # Sec. 4.1
  eccentricity: 0


integrator:
  method: encke             # linear part and the known inputs' (station motion, loads, fans) response exact,
  max_step: 500 ms          # the small rest of the dynamics sampled once per macro step (5e-9 ug from the reference)

output:
  rate: 100 Hz
  accelerations: interpolated   # the integrator's own y' (encke: A y + B w + the rest's quadratic)

station:
  mode: free                # the station is a body in this run (not the thesis's prescribed motion)
  mass: 4.0e5 kg            # ~500 x the rack (Sec. 6.1)
  inertia:
    diagonal: [1.02e8, 0.91e8, 1.64e8]   # not from the thesis (docs/thesis-numbers.md)
    unit: kg*m^2
  attitude: [-2 deg, -3 deg, 1 deg]      # illustrative TEA within 3.5 deg (Sec. 4.4)
  # Illustrative PD attitude hold (not from the thesis).  With I ~ 1e8 kg m^2,
  # kp = 1e4 N m/rad gives w_n = sqrt(kp/I) ~ 0.01 rad/s (period ~ 600 s) and
  # kd = 1.4e6 N m s/rad gives zeta = kd / (2 sqrt(kp I)) ~ 0.55-0.73 on the
  # three axes: a stable loop far below the 3 Hz rotor and the 0.07 Hz rack
  # modes, and ~40x the gravity-gradient stiffness 3 n^2 dI ~ 3e2 N m/rad.
  attitude_control:
    kp: [1e4 N*m/rad, 1e4 N*m/rad, 1e4 N*m/rad]
    kd: [1.4e6 N*m*s/rad, 1.4e6 N*m*s/rad, 1.4e6 N*m*s/rad]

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

umbilicals:
  - name: umbilical
    rack: rack
    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]            # Appendix B
    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]  # Appendix B
    point: [-0.363 ft, -0.342 ft, -2.42 ft]                             # Appendix B
    damping_ratio: 0.015    # Appendix D
    preload: spring

disturbers:
  - name: centrifuge
    body: station
    position: [0 m, 3.5 m, 0 m]   # illustrative, near the rack, station axes from the station CM
    axis: [0, 0, 1]
    rotor_mass: 50 kg       # illustrative station-side machine
    rotor_radius: 0.3 m
    # Appendix C rule: m_p = 0.25 kg, e = 1.5 mm -> force m_p e W^2 = 0.133 N.
    speed: 3 Hz             # revolutions per second: 3 Hz = 180 rpm = 18.85 rad/s

points:
  - name: experiment        # r_p (Appendix B / F)
    body: rack
    position: [1.75 ft, 1.59 ft, 3.17 ft]
