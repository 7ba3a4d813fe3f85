# A heavy lift in a swell: the barge's own deck crane (boom slewed to port, over the quay)
# picks an 80 t module off the quay with a 2 m side lead, so the module swings on its 10 m
# wire (pendulum period 2 pi sqrt(l / g), about 6.4 s) while its weight heels the barge to
# port through the boom tip; at 60 s it is landed on deck (at once: the crane does not slew
# under a hanging load yet). A JONSWAP beam sea of 1 m Hs moves the barge all along.
# replay.html shows the crane, the wire and the swinging module on the waves.
name: crane-lift
environment:
  waves:
    type: jonswap
    significant_height: 1.0      # m
    peak_period: 8.0             # s
    gamma: 3.3
    components: 30               # all drawn by the replay (it draws at most 32)
    seed: 7
    heading_deg: 90              # beam seas from starboard
    ramp_time: 10.0
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  added_mass: {surge: 5.0e5, sway: 1.0e7, heave: 1.0e7, roll: 1.6e8, pitch: 6.4e9, yaw: 6.4e9}
  damping:
    linear: {surge: 1.0e5, sway: 1.0e6, heave: 2.0e6, pitch: 1.0e9, yaw: 1.0e8}
    roll_damping_ratio: 0.05
cranes:
  - {name: deck_crane, pedestal: [10.0, 6.0, 12.0], boom_length: 24.0, slew_deg: 90.0, luff_deg: 40.0, mass: 20000.0, capacity: 100000.0}
cargo:
  - name: module
    mass: 80000.0
    size: [8.0, 5.0, 3.0]
    centre_of_gravity: [10.0, 4.0, 11.5]
    lift: {crane: deck_crane, wire_length: 10.0, wire_stiffness: 5.0e7, wire_damping: 2.0e5, start: 5.0, duration: 5.0, release: 60.0, pick_offset: [0.0, 2.0]}
simulation:
  duration: 90.0
  output_interval: 0.2
