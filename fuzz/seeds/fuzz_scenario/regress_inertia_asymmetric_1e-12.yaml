# regression: off-diagonals (2,3) and (3,2) differ by a relative 1e-12 (passed the loader, failed in Simbody Inertia(Mat33))
name: asym
duration: 1 s
orbit: {altitude: 400 km, eccentricity: 0}
station: {mode: prescribed, mass: 4.0e5 kg, inertia: {diagonal: [1.02e8, 0.91e8, 1.64e8], unit: kg*m^2}}
racks:
  - name: rack
    mass: 800 kg
    inertia:
      value:
        - [183, -0.0076831, 0.11565]
        - [-0.0076831, 194.99, -7.1478]
        - [0.11565, -7.147800000007148, 81.279]
      unit: slug*ft^2
    position: [0 m, 3 m, 1.5 m]
umbilicals:
  - {name: umbilical, rack: rack, k_translation: [1200 N/m, 1500 N/m, 1500 N/m],
     k_rotation: [70 N*m/rad, 150 N*m/rad, 100 N*m/rad], point: [0 m, 0 m, -0.7 m], damping_ratio: 0.015}
