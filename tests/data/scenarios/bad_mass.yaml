name: bad-mass
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: -5.0
  centre_of_gravity: [0.0, 0.0, 6.0]
