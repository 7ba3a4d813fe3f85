# Golden-file regression case: one 200 t item handed over by the quay crane onto the
# PHYSICS.md box barge at y = 5 m, kg = 11 m, then a decay to the new static heel. Kept
# short (40 s, 1 s rows) so the regression test runs in well under a second.
name: short-loading
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  added_mass: {heave: 1.0e7, roll: 1.6e8, pitch: 6.4e9}
  damping:
    linear: {heave: 4.0e6, pitch: 4.0e9}
    roll_damping_ratio: 0.2
cargo:
  - name: module
    mass: 2.0e5
    size: [10.0, 4.0, 2.0]
    centre_of_gravity: [0.0, 5.0, 11.0]
    load: {time: 1.0, duration: 5.0}
loads:
  - {type: heeling_moment, value: {type: ramp, start: 20.0, duration: 5.0, to: 1.0e6}}
simulation:
  duration: 40.0
  output_interval: 1.0
  integrator: cpodes
  accuracy: 1.0e-7
compare: [linear]
