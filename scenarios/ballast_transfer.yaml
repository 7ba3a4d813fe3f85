# Counter-ballasting: a heavy deck load on the port side, then water pumped from the port
# wing tank to the starboard one to bring the barge back upright.
name: ballast-transfer
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 9.0e6
  centre_of_gravity: [0.0, 0.0, 5.5]
  radii_of_gyration: [7.0, 25.0, 25.0]
  added_mass: {heave: 1.0e7, roll: 1.6e8, pitch: 6.4e9}
  damping:
    linear: {heave: 2.0e6, pitch: 1.0e9}
    roll_damping_ratio: 0.05
cargo:
  - name: module
    mass: 200000.0
    size: [10.0, 6.0, 4.0]
    centre_of_gravity: [0.0, 5.0, 12.0]
    load: {time: 10.0, duration: 30.0}
tanks:
  - {name: wing_port, centre: [0.0, 8.0, 2.5], size: [20.0, 4.0, 5.0], initial_volume: 200.0}
  - {name: wing_stbd, centre: [0.0, -8.0, 2.5], size: [20.0, 4.0, 5.0], initial_volume: 200.0}
transfers:
  - {from: wing_port, to: wing_stbd, start: 60.0, volume: 120.0, flow_rate: 1.0}
simulation:
  duration: 300.0
  output_interval: 0.2
  # cpodes (implicit, variable order) here so that the key is exercised; the default,
  # rk_merson, was the fastest in bench/simulation_bench
  integrator: cpodes
compare: [linear]
