# bad input: racks given as a mapping
name: bad
orbit:
  altitude: 400 km
racks:
  name: rack
  mass: 1 kg
