# The lift of scenarios/anti_heeling.yaml with a PID anti-heeling law on the same pump,
# sampled at 10 Hz: kp 2 m^3/s per deg of heel, ki 0.02 m^3/s per deg s, no derivative;
# clamping anti-windup while the pump is at its 1.5 m^3/s limit.
name: anti-heeling-pid
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 9.0e6
  centre_of_gravity: [0.0, 0.0, 5.5]
  radii_of_gyration: [7.0, 25.0, 25.0]
  added_mass: {heave: 1.0e7, roll: 1.6e8, pitch: 6.4e9}
  damping:
    linear: {heave: 2.0e6, pitch: 1.0e9}
    roll_damping_ratio: 0.1
cargo:
  - name: module
    mass: 150000.0
    size: [10.0, 6.0, 4.0]
    centre_of_gravity: [0.0, 7.0, 12.0]
    load: {time: 20.0, duration: 30.0}
    ship_crane: true
tanks:
  - {name: wing_port, centre: [0.0, 8.0, 2.5], size: [20.0, 4.0, 5.0], initial_volume: 200.0}
  - {name: wing_stbd, centre: [0.0, -8.0, 2.5], size: [20.0, 4.0, 5.0], initial_volume: 200.0}
controllers:
  - name: anti_heel
    signal: roll_deg
    setpoint: 0.0
    law: {type: pid, kp: 2.0, ki: 0.02, kd: 0.0}
    actuator: {type: pump, from: wing_port, to: wing_stbd, max_flow: 1.5}
    sample_period: 0.1
simulation:
  duration: 300.0
  output_interval: 0.5
compare: [linear]
