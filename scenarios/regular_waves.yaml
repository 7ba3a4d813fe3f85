# The box barge in regular beam seas (waves travelling to +y, i.e. from starboard).
name: regular-waves
environment:
  waves: {type: regular, amplitude: 0.5, period: 8.0, heading_deg: 90, ramp_time: 16.0}
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  added_mass: {sway: 1.0e7, heave: 1.0e7, roll: 1.6e8, pitch: 6.4e9, yaw: 6.4e9}
  damping:
    linear: {sway: 1.0e6, heave: 2.0e6, pitch: 1.0e9, yaw: 1.0e8}
    roll_damping_ratio: 0.05
simulation:
  duration: 300.0
  output_interval: 0.1
compare: [linear]
