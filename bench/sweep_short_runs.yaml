# The sweep benchmark's base case (bench/sweep_run.sh): roll decay of the box barge, 10 s
# simulated, output every 0.5 s, so that a case costs little more than its set-up and files.
name: sweep-short-run
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  added_mass: {heave: 1.0e7, roll: 1.6e8, pitch: 6.4e9}
  damping:
    linear: {heave: 2.0e6, pitch: 1.0e9}
    quadratic: {roll: 5.0e8}
    roll_damping_ratio: 0.03
simulation:
  duration: 10.0
  output_interval: 0.5
  start_at_equilibrium: true
  initial_offset: {roll_deg: 5.0, pitch_deg: 0.0, heave_m: 0.0}
