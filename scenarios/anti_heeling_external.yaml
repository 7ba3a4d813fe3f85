# The lift of scenarios/anti_heeling_pid.yaml with the pump's command left to a controller
# outside the scenario: the law {type: external} holds whatever the stepping API
# (shipmotion.Simulation, api::Simulation) sets with set_input("pump", flow) (m^3/s, from
# the port wing tank to the starboard one, limited to 1.5 m^3/s), 0 until then. Run as it
# is, the pump stays off and the barge heels about 2.5 deg to port.
name: anti-heeling-external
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
    law: {type: external}
    actuator: {name: pump, type: pump, from: wing_port, to: wing_stbd, max_flow: 1.5}
    sample_period: 0.1
simulation:
  duration: 300.0
  output_interval: 0.5
