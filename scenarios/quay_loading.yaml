# The default demo: three 40 ft containers lifted onto a box barge at a quay by the quay
# crane, one after the other. Heel, drafts and GM over time, compared with the paper's
# model (A) and the linearised-restoring model (B).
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
simulation:
  duration: 200.0
  output_interval: 0.1
  accuracy: 1.0e-6
  start_at_equilibrium: true
compare: [paper, linear]
