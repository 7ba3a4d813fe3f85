name: syntax-error
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0
  mass: 1.025e7
