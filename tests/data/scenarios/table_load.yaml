name: table-load
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
loads:
  - {type: heeling_moment, value: {type: table, file: moment.csv}}
