# bad input: no racks section
name: bad
orbit:
  altitude: 400 km
