# The 1 h box loading case of bench/simulation_bench (BM_CraneLoadingAndBallastOneHour) as
# a scenario file, for bench/report_cost.sh: three 50 t containers by quay crane (30 s
# hand-overs at 60, 180 and 300 s) and a 40 m^3 ballast transfer from 600 s, 1 s rows.
name: loading-1h
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [8.0, 25.0, 26.0]
  added_mass: {surge: 5.125e5, sway: 1.025e7, heave: 1.025e7, roll: 1.312e8, pitch: 6.40625e9, yaw: 6.929e9}
  damping:
    linear: {surge: 1.0e5, sway: 1.0e6, heave: 2.0e6, pitch: 1.0e9, yaw: 1.0e8}
    roll_damping_ratio: 0.05
cargo:
  - {name: c1, mass: 5.0e4, size: [12.2, 2.44, 2.59], centre_of_gravity: [-30.0, 5.0, 11.3], load: {time: 60.0, duration: 30.0}}
  - {name: c2, mass: 5.0e4, size: [12.2, 2.44, 2.59], centre_of_gravity: [0.0, -3.0, 11.3], load: {time: 180.0, duration: 30.0}}
  - {name: c3, mass: 5.0e4, size: [12.2, 2.44, 2.59], centre_of_gravity: [30.0, 2.0, 11.3], load: {time: 300.0, duration: 30.0}}
tanks:
  - {name: wing_port, centre: [0.0, 7.0, 2.0], size: [10.0, 4.0, 4.0], initial_volume: 120.0}
  - {name: wing_starboard, centre: [0.0, -7.0, 2.0], size: [10.0, 4.0, 4.0], initial_volume: 40.0}
transfers:
  - {from: wing_port, to: wing_starboard, start: 600.0, volume: 40.0, flow_rate: 0.2}
simulation:
  duration: 3600.0
  output_interval: 1.0
