# bad input: racks: [] (no rack)
name: bad
orbit:
  altitude: 400 km
racks: []
