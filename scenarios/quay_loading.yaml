# The default demo: three 40 ft containers lifted onto a box barge at a quay by the quay
# crane, one after the other. Heel, drafts and GM over time, compared with the paper's
# model (A) and the linearised-restoring model (B). The barge lies port side to the quay,
# held by six mooring lines and two fenders (README "moorings[i]", "fenders[i]").
name: quay-loading
description: Three containers loaded by crane hand-over onto a 100 x 20 x 10 m box barge.
environment:
  water_density: 1025.0          # kg/m^3
  gravity: 9.81                  # m/s^2
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7                  # kg: draft 5.0 m (rho L B T = 1025 * 100 * 20 * 5)
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  added_mass: {surge: 5.0e5, sway: 1.0e7, heave: 1.0e7, roll: 1.6e8, pitch: 6.4e9, yaw: 6.4e9}
  damping:
    linear: {heave: 2.0e6, pitch: 1.0e9, yaw: 1.0e8}
    roll_damping_ratio: 0.05
cargo:
  - name: c1
    mass: 30000.0                # kg
    size: [12.2, 2.44, 2.59]     # m
    centre_of_gravity: [20.0, 6.0, 11.3]
    load: {time: 10.0, duration: 20.0}
  - name: c2
    mass: 30000.0
    size: [12.2, 2.44, 2.59]
    centre_of_gravity: [0.0, 6.0, 11.3]
    load: {time: 60.0, duration: 20.0}
  - name: c3
    mass: 30000.0
    size: [12.2, 2.44, 2.59]
    centre_of_gravity: [-20.0, 6.0, 11.3]
    load: {time: 110.0, duration: 20.0}
# The quay is to port: its face 10 m from the centreline (the hull's side), its top and the
# bollards 5 m above the water, level with the deck edge at draft 5 m, where the fairleads
# are. Lines and fenders act at that one height, so that their pull and push make no heeling
# couple: the heel is the cargo's alone. Bow and stern lines are synthetic (a stiffening
# load-extension table), springs and breast lines linear; each line is pretensioned to
# 50 kN, which pulls the barge against the fenders with 188 kN (2 x 50 kN x (15/25 + 7/25
# + 1)); the fender faces are set 0.094 m into the hull's side, the deflection at which
# each takes half of that (94 kN on its first segment of 1 MN/m), so that the barge starts
# at rest in surge, sway and yaw. Fore-aft symmetric: no surge force and no yaw moment.
moorings:
  - {name: bow_line, fairlead: [48.0, 10.0, 10.0], anchor: [68.0, 25.0, 5.0], pretension: 5.0e4,
     table: [[0.5, 1.0e5], [1.0, 3.0e5], [1.5, 6.0e5]], damping: 5.0e4}
  - {name: stern_line, fairlead: [-48.0, 10.0, 10.0], anchor: [-68.0, 25.0, 5.0], pretension: 5.0e4,
     table: [[0.5, 1.0e5], [1.0, 3.0e5], [1.5, 6.0e5]], damping: 5.0e4}
  - {name: fwd_spring, fairlead: [10.0, 10.0, 10.0], anchor: [-14.0, 17.0, 5.0], pretension: 5.0e4,
     stiffness: 4.0e5, damping: 5.0e4}
  - {name: aft_spring, fairlead: [-10.0, 10.0, 10.0], anchor: [14.0, 17.0, 5.0], pretension: 5.0e4,
     stiffness: 4.0e5, damping: 5.0e4}
  - {name: fwd_breast, fairlead: [30.0, 10.0, 10.0], anchor: [30.0, 25.0, 5.0], pretension: 5.0e4,
     stiffness: 3.0e5, damping: 5.0e4}
  - {name: aft_breast, fairlead: [-30.0, 10.0, 10.0], anchor: [-30.0, 25.0, 5.0], pretension: 5.0e4,
     stiffness: 3.0e5, damping: 5.0e4}
fenders:
  - {name: fwd_fender, position: [25.0, 9.906, 5.0], normal: [0.0, -1.0, 0.0],
     hull_point: [25.0, 10.0, 10.0], table: [[0.1, 1.0e5], [0.3, 5.0e5], [0.5, 1.5e6]], friction: 0.1}
  - {name: aft_fender, position: [-25.0, 9.906, 5.0], normal: [0.0, -1.0, 0.0],
     hull_point: [-25.0, 10.0, 10.0], table: [[0.1, 1.0e5], [0.3, 5.0e5], [0.5, 1.5e6]], friction: 0.1}
simulation:
  duration: 200.0
  output_interval: 0.1
  accuracy: 1.0e-6
  start_at_equilibrium: true
compare: [paper, linear]
