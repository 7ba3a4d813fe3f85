# The box barge in irregular head seas from a JONSWAP spectrum (fixed seed: reproducible).
name: jonswap
environment:
  waves:
    type: jonswap
    significant_height: 2.0      # m
    peak_period: 9.0             # s
    gamma: 3.3
    components: 100
    seed: 42
    heading_deg: 180
    ramp_time: 20.0
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  added_mass: {surge: 5.0e5, heave: 1.0e7, roll: 1.6e8, pitch: 6.4e9}
  damping:
    linear: {surge: 1.0e5, heave: 2.0e6, pitch: 1.0e9, yaw: 1.0e8}
    roll_damping_ratio: 0.05
simulation:
  duration: 600.0
  output_interval: 0.2
compare: [linear]
