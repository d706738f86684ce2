# RME rack on ARIS, the STS-79 flight test (thesis Sec. 9.2; Appendices B, E
# and F): the high-gain controller (loop gain 2), actuator #8 out, CG
# decoupling, the 8th-order elliptic filters at 25 Hz, the pk entries the RME
# code zeroes.  docs/aris.md "RME variants" explains every choice below.
name: rme_high_gain
description: >-
  RME rack (27.6 slug) on the measured minimum-umbilical stiffness Kmu, ARIS high-gain controller
  (loop gain 2, 8th-order 25 Hz elliptic, actuator 8 failed, CG decoupling), station prescribed,
  broadband random station acceleration on x, y and z for the 1/3-octave isolation comparison.
duration: 600 s             # >= 24 periods of the lowest RME band (0.04 Hz, Sec. 9.2)

orbit:
  altitude: 400 km          # circular orbit (Sec. 4.1)
  eccentricity: 0

# The 25 Hz elliptic filters hold an explicit method to ~110 steps per
# simulated second. encke advances the model's linear part and the broadband
# station motion's linear response exactly at every sample and samples only the
# small rest (the full nonlinear model, every term on, minus its linear part)
# once per macro step: 8e-7 ug from the dopri5 1e-12 reference
# (docs/performance.md, "Encke integration").
integrator:
  method: encke             # linear part and the known inputs' (station motion, loads, fans) response exact,
  max_step: 1 s             # the small rest of the dynamics sampled once per macro step (8e-7 ug from the reference)

output:
  rate: 20 Hz               # the RME comparison is valid 0.04-1.2 Hz (Sec. 9.2)
  accelerations: interpolated   # the integrator's own y' (encke: A y + B w + the rest's quadratic)

station:
  mode: prescribed          # station is a predetermined motion (Sec. 7.3)
  mass: 4.0e5 kg            # ~400,000 kg (Sec. 6.1)
  inertia:
    diagonal: [1.02e8, 0.91e8, 1.64e8]
    unit: kg*m^2
  attitude: [-2 deg, -3 deg, 1 deg]   # illustrative TEA, as baseline_aris.yaml

racks:
  - name: rack
    mass: 27.6 slug         # RME M_R (Appendix B / F)
    inertia:                # RME I_R about the rack CM, rack axes (Appendix B / F)
      value:
        - [113, 2.7, 2]
        - [2.7, 123, 5.7]
        - [2, 5.7, 47]
      unit: slug*ft^2
    position: [0 m, 3.0 m, 1.5 m]   # illustrative, as baseline_aris.yaml

umbilicals:
  # The measured aggregate stiffness Kmu (minimum umbilical, umbilical + actuators,
  # at the rack CM; Appendix F) as one element at the CM.  It already holds the
  # actuators' flex-joint stiffness, so aris.passive_stiffness is off below: the
  # total at the CM is Kmu exactly, in the model and in the controller's pk.
  - name: umbilical
    rack: rack
    point: [0 ft, 0 ft, 0 ft]
    stiffness:
      units: thesis         # lbf/ft, lbf, lbf*ft/rad; order x y z thx thy thz
      value:
        - [64.5,  3.6,  2.6,   4.5, -194,   31]
        - [3.6,  54.5,  0,   145,    -12,  -17]
        - [2.6,   0,   49.2, -20,     11,    5]
        - [4.5, 145,  -20,   503,    -29,  -54]
        - [-194, -12,  11,   -29,    662,  -86]
        - [31,  -17,    5,   -54,    -86,   72.4]
    damping_ratio: 0.015    # zeta on every mode of M^-1 Kmu (Appendices D, F)
    preload: spring

disturbances:
  station:
    random:
      # Broadband station acceleration at the interface, one independent record
      # per axis (uncorrelated, so x->x, y->y, z->z transmissibilities can be
      # estimated from the one run with cross-spectra), flat 1 ug^2/Hz over
      # 0.02-2 Hz: covers the 0.04-1.2 Hz bands of the RME flight data.
      - kind: translation
        axis: [1, 0, 0]
        psd_frequency: [0.02 Hz, 2 Hz]
        psd_value: {value: [1, 1], unit: ug^2/Hz}
        f_min: 0.02 Hz
        f_max: 2 Hz
        seed: 11
      - kind: translation
        axis: [0, 1, 0]
        psd_frequency: [0.02 Hz, 2 Hz]
        psd_value: {value: [1, 1], unit: ug^2/Hz}
        f_min: 0.02 Hz
        f_max: 2 Hz
        seed: 12
      - kind: translation
        axis: [0, 0, 1]
        psd_frequency: [0.02 Hz, 2 Hz]
        psd_value: {value: [1, 1], unit: ug^2/Hz}
        f_min: 0.02 Hz
        f_max: 2 Hz
        seed: 13

aris:
  enabled: true
  rack: rack
  loop_gain: 2              # RME high gain (App. E)
  target_frequency: 1.4 rad/s   # pk target omega [read]
  failed_actuators: [8]     # RME ran without actuator #8 (Sec. 9, App. F)
  passive_stiffness: false  # inside Kmu (see umbilicals above)
  controller:
    # the 8th-order elliptic filters are [lost] in the OCR: designed here as
    # elliptic low-passes at the stated 25 Hz corner, 0.5 dB ripple, 60 dB stopband
    elliptic: {elliptic: {order: 8, passband: 25 Hz, ripple: 0.5 dB, stopband: 60 dB}}
    # lag: the high-gain lag filter's coefficients are [lost]: unity (the default)
    pk:
      zero: [[3, 4], [3, 5], [4, 3], [4, 5]]   # 0-based: the RME code's pk(4,5), pk(4,6), pk(5,4), pk(5,6)
    cg: [0.015 ft, 0.02 ft, -0.065 ft]          # CG decoupling [read: sign of cgz]
