# The paper's Fig. 4 case (src/paper/paper_studies.h: V = 1e5 m^3, a box 250 x 32 m at 12.5 m
# draft, KG 11 m, k_xx = 0.35 B, added roll inertia 20 %, a 50 t item landed at 0.5 s 10 m to
# starboard, 20 m aft, 15 m above keel, a constant heeling moment of 5e5 N m) with an
# anti-heeling PI law on a pump between two wing tanks 24 m apart. Model A, the paper's
# equations (2)-(3) without restoring, grows without bound (theta = M t^2 / (2 I)); the
# controlled simulation (model C) stays bounded and returns to upright, and model B of the
# closed loop follows it. `shipmotion compare scenarios/paper_fig4_pi.yaml` shows the three
# and the run without control; the report says where each model holds.
name: paper-fig4-pi
vessel:
  hull: {type: box, length: 250.0, beam: 32.0, depth: 25.0}
  mass: 1.025e8
  centre_of_gravity: [0.0, 0.0, 11.0]
  radii_of_gyration: [11.2, 62.5, 62.5]
  added_mass: {heave: 8.2e7, roll: 2.57e9, pitch: 3.2e11, yaw: 3.2e11}
  damping:
    roll_damping_ratio: 0.05
cargo:
  - name: item
    mass: 50000.0
    size: [4.0, 4.0, 4.0]
    centre_of_gravity: [-20.0, -10.0, 15.0]
    load: {time: 0.5, duration: 0.0}   # landed at once on the upright vessel
tanks:
  - {name: wing_port, centre: [0.0, 12.0, 3.0], size: [20.0, 4.0, 6.0], initial_volume: 200.0}
  - {name: wing_stbd, centre: [0.0, -12.0, 3.0], size: [20.0, 4.0, 6.0], initial_volume: 200.0}
loads:
  - {type: heeling_moment, value: 5.0e5}
controllers:
  - name: anti_heel
    signal: roll_deg
    setpoint: 0.0
    # kp 150 m^3/s per rad, ki 0.5 m^3/s per rad s (Routh: stable below kp = 320 per rad)
    law: {type: pid, kp: 2.618, ki: 0.008727}
    actuator: {type: pump, from: wing_port, to: wing_stbd, max_flow: 2.0}
    sample_period: 0.1
simulation:
  duration: 300.0
  output_interval: 0.5
compare: [paper, linear]
