name: bad
duration: 10 s
orbit: {altitude: 400 km, eccentricity: 0}
station:
  mode: prescribed
  mass: 4.0e5 kg
  inertia: {diagonal: [1.02e8, 0.91e8, 1.64e8], unit: kg*m^4444444444444444444444444444444444444444444444444444444444442}
