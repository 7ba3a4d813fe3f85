# Heavy lift at the quay (issue 12): the barge's own crane picks a 200 t module from the quay
# on the port side, slews it over the deck and lands it aft. The module hangs on an elastic
# wire and swings; its weight acts on the hull at the boom tip wherever it swings, and the
# crane's own 40 t move with the boom.
#
# Counter-ballast: the plan pumps 270 m^3 from the port wing tank to the starboard one while
# the hoist takes the weight (the module's moment at the tip grows linearly, and so does the
# water's), and 216 m^3 back while the boom slews inboard; a PID anti-heeling pump trims
# what is left (the slew moves the tip as the sine of the slew angle, the pumps linearly). The report's
# "Lifting" section shows heel, swing and wire tension against time and the IMO 2008 IS Code
# Part B 2.9 lifting criteria (heel from the lift, residual freeboard, residual righting
# area, and the roll-back if the wire broke at the worst instant). `shipmotion hydrostatics`
# writes the same criteria to hydrostatics.json.
#
# Sequence (s): 60-180 hand-over (the hoist takes the weight, the module leaves the quay)
# with the counter-ballast; 185-205 hoist 12 -> 8 m; 210-330 slew 90 -> 180 deg (boom from
# port to aft, the kinks blended over 10 s) with the ballast pumped back; 335-380 lower to
# the deck; 390 landed at its slot. Then it settles to 450 s.
name: heavy-lift
description: A 200 t module lifted from the quay by the barge's own crane, slewed and landed.
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 9.0e6
  centre_of_gravity: [0.0, 0.0, 5.5]
  radii_of_gyration: [7.0, 25.0, 25.0]
  added_mass: {surge: 5.0e5, sway: 1.0e7, heave: 1.0e7, roll: 1.6e8, pitch: 6.4e9, yaw: 6.4e9}
  damping:
    linear: {heave: 2.0e6, pitch: 1.0e9, yaw: 1.0e8}
    roll_damping_ratio: 0.1
# Moored port side to the quay as in quay_loading.yaml (README "moorings[i]", "fenders[i]"):
# the quay's face 10 m from the centreline (the hull's side), six lines from fairleads on the
# deck edge to bollards 5.2 m above the water (level with the deck edge at the start, draft
# 4.79 m; the module sinks the barge 0.1 m), each pretensioned to 50 kN, which pulls the
# barge against the two fenders with 188 kN (2 x 50 kN x (15/25 + 7/25 + 1)); the fender
# faces are set 0.094 m into the hull's side, where each takes half of that, so the barge
# starts at rest in surge, sway and yaw. Lines and fenders act at the deck edge, one height:
# their pull and push make no heeling couple. The lines hold the barge where the linear
# surge, sway and yaw damping held it before.
moorings:
  - {name: bow_line, fairlead: [48.0, 10.0, 10.0], anchor: [68.0, 25.0, 5.2], pretension: 5.0e4,
     table: [[0.5, 1.0e5], [1.0, 3.0e5], [1.5, 6.0e5]], damping: 5.0e4}
  - {name: stern_line, fairlead: [-48.0, 10.0, 10.0], anchor: [-68.0, 25.0, 5.2], pretension: 5.0e4,
     table: [[0.5, 1.0e5], [1.0, 3.0e5], [1.5, 6.0e5]], damping: 5.0e4}
  - {name: fwd_spring, fairlead: [10.0, 10.0, 10.0], anchor: [-14.0, 17.0, 5.2], pretension: 5.0e4,
     stiffness: 4.0e5, damping: 5.0e4}
  - {name: aft_spring, fairlead: [-10.0, 10.0, 10.0], anchor: [14.0, 17.0, 5.2], pretension: 5.0e4,
     stiffness: 4.0e5, damping: 5.0e4}
  - {name: fwd_breast, fairlead: [30.0, 10.0, 10.0], anchor: [30.0, 25.0, 5.2], pretension: 5.0e4,
     stiffness: 3.0e5, damping: 5.0e4}
  - {name: aft_breast, fairlead: [-30.0, 10.0, 10.0], anchor: [-30.0, 25.0, 5.2], pretension: 5.0e4,
     stiffness: 3.0e5, damping: 5.0e4}
fenders:
  - {name: fwd_fender, position: [25.0, 9.906, 5.2], normal: [0.0, -1.0, 0.0],
     hull_point: [25.0, 10.0, 10.0], table: [[0.1, 1.0e5], [0.3, 5.0e5], [0.5, 1.5e6]], friction: 0.1}
  - {name: aft_fender, position: [-25.0, 9.906, 5.2], normal: [0.0, -1.0, 0.0],
     hull_point: [-25.0, 10.0, 10.0], table: [[0.1, 1.0e5], [0.3, 5.0e5], [0.5, 1.5e6]], friction: 0.1}
cranes:
  - name: deck_crane
    pedestal: [0.0, 6.0, 10.0]         # m in B: on deck, 4 m inboard of the port side
    boom_length: 25.0                  # m
    slew_deg: {type: table, points: [[0, 90], [210, 90], [330, 180]]}   # port -> aft
    luff_deg: 50.0                     # tip 29.15 m above the keel, 16.07 m out
    mass: 40000.0                      # kg
    capacity: 250000.0                 # kg
    blend_time: 10.0                   # s
cargo:
  - name: module
    mass: 200000.0
    size: [8.0, 6.0, 4.0]
    centre_of_gravity: [-16.07, 6.0, 12.0]   # under the tip at slew 180, on deck
    lift:
      crane: deck_crane
      wire_length: {type: table, points: [[0, 12], [185, 12], [205, 8], [335, 8], [380, 17.1]]}
      wire_stiffness: 5.0e7            # N/m
      wire_damping: 2.0e6              # N s/m
      start: 60.0
      duration: 120.0
      release: 390.0
tanks:
  # 70 m^3 more to starboard balance the crane's own moment at slew 90 (upright at t = 0)
  - {name: wing_port, centre: [0.0, 8.0, 3.5], size: [30.0, 4.0, 6.0], initial_volume: 350.0}
  - {name: wing_stbd, centre: [0.0, -8.0, 3.5], size: [30.0, 4.0, 6.0], initial_volume: 420.0}
transfers:
  - {from: wing_port, to: wing_stbd, start: 60.0, volume: 270.0, flow_rate: 2.25}
  - {from: wing_stbd, to: wing_port, start: 210.0, volume: 216.0, flow_rate: 1.8}
controllers:
  - name: anti_heel
    signal: roll_deg
    setpoint: 0.0
    law: {type: pid, kp: 0.5, ki: 0.01, kd: 0.0}
    actuator: {type: pump, from: wing_port, to: wing_stbd, max_flow: 0.5}
    sample_period: 0.5
simulation:
  duration: 450.0
  output_interval: 0.5
