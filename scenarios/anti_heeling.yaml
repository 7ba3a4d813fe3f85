# Anti-heeling on a heavy lift: the barge's own crane lifts a 150 t module from the quay on
# the port side (its weight is on the hull from lift-off; the crane's slewing is not modelled
# yet: the module hangs where it lands, 7 m to port). Uncontrolled the barge heels up to
# 2.7 deg to port as the crane takes the weight and settles at 1.55 deg. An on/off anti-heeling system, as on heavy-lift vessels and container
# ships, runs a reversible pump at full flow (1.5 m^3/s) from the port wing tank to the
# starboard one once the heel leaves a 0.3 deg band, and stops it inside 0.15 deg.
# timeseries.csv shows the heel, the pump's command and the tank volumes; `shipmotion compare`
# runs the lift a second time with the pump off and reports both (the heel outside the 0.3 deg
# band, the water moved); scenarios/anti_heeling_pid.yaml is the same lift with a PID law.
name: anti-heeling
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
    law: {type: on_off, deadband: 0.3, hysteresis: 0.15}
    actuator: {type: pump, from: wing_port, to: wing_stbd, max_flow: 1.5}
    sample_period: 0.5
simulation:
  duration: 300.0
  output_interval: 0.5
compare: [linear]
