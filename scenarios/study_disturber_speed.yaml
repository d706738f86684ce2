# Study (arisim sweep, docs/studies.md): an onboard fan imbalance on the
# baseline rack, swept over its speed and its location on the rack, with ARIS
# on and off.  The worst 1/3-octave band ratio against the ISS requirement is
# plotted against speed by `arisim plot TABLE.h5` (docs/validation.md).
#   arisim sweep scenarios/study_disturber_speed.yaml -o study_disturber_speed.h5 --jobs 2
base: baseline_aris.yaml        # SIM_BSLN rack, full umbilical set, ARIS controller (thesis Sec. 8.3)
duration: 30 s                  # short runs: 20 s analysed after the discard below
overrides:
  - output.rate=50 Hz           # Nyquist 25 Hz: above the 20 Hz band's upper edge (22.4 Hz)
  - disturbances.station.sines=[]   # no station input: the fan alone
  # A small fan sized by the Appendix C rule (imbalance mass 0.5 % of the
  # rotor's 2 kg, eccentricity 0.5 % of its 0.1 m radius: m_p e = 5e-6 kg m),
  # as in rotating_disturber.yaml; speed and position set by the grid.
  - disturbers:
      - name: fan
        body: rack
        position: [1.75 ft, 1.59 ft, 3.17 ft]
        axis: [0, 0, 1]
        rotor_mass: 2 kg
        rotor_radius: 0.1 m
        speed: 600 rpm
study:
  grid:                         # 3 x 12 x 2 = 72 cases; case id = row-major (location slowest)
    disturbers[0].position:     # rack axes from the rack CM
      - [1.75 ft, 1.59 ft, 3.17 ft]     # upper corner r_p, the science point (Appendix B / F)
      - [0 ft, 0 ft, 0 ft]              # at the rack CM
      - [-1.75 ft, -1.59 ft, -3.17 ft]  # the opposite lower corner
    disturbers[0].speed: [0.5 Hz, 0.7 Hz, 1 Hz, 1.4 Hz, 2 Hz, 2.8 Hz, 4 Hz, 5.6 Hz, 8 Hz, 11 Hz, 16 Hz, 20 Hz]
    aris.enabled: [true, false]
outputs:
  signals: [rack, points/experiment]
  requirement: iss
  discard: 10 s                 # the start-up transient of the modes and the controller
  time_histories: false
