# bad input: racks[0].station_node names no station node
name: bad
duration: 10 s
orbit:
  altitude: 400 km
  eccentricity: 0
terms:
  coriolis: true
output:
  rate: 100 Hz
station:
  mode: flexible
  nodes:
    - {name: site_a, position: [0 m, 3 m, 1.5 m]}
    - {name: pump, position: [20 m, -5 m, 2 m]}
  modes:
    - frequency: 0.8 Hz
      damping_ratio: 0.01
      modal_mass: 1.0e4 kg
      shape:
        site_a: {translation: [0.0, 0.0, 1.0], rotation: [0 rad/m, 0.01 rad/m, 0 rad/m]}
  mass: 4.0e5 kg
  inertia: {diagonal: [1.02e8, 0.91e8, 1.64e8], unit: kg*m^2}
racks:
  - name: rack
    mass: 54.916 slug
    inertia:
      value:
        - [183, -0.0076831, 0.11565]
        - [-0.0076831, 194.99, -7.1478]
        - [0.11565, -7.1478, 81.279]
      unit: slug*ft^2
    position: [0 m, 3 m, 1.5 m]
    station_node: site_x
umbilicals:
  - name: umbilical
    rack: rack
    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]
    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]
    point: [-0.363 ft, -0.342 ft, -2.42 ft]
    damping_ratio: 0.015
points:
  - name: experiment
    position: [1.75 ft, 1.59 ft, 3.17 ft]
