# The whole-run benchmark of the Froude-Krylov load on a mesh hull (bench/wigley_run.sh): a
# Wigley hull from the built-in generator (2,638 triangles) in a 100-component JONSWAP sea,
# 60 s simulated. The hull and sea of scenarios/jonswap.yaml with the box replaced.
name: wigley_jonswap_60s
environment:
  waves:
    type: jonswap
    significant_height: 2.0      # m
    peak_period: 9.0             # s
    gamma: 3.3
    components: 100
    seed: 42
    heading_deg: 180
    ramp_time: 20.0
vessel:
  hull: {type: wigley, length: 100.0, beam: 10.0, draft: 6.25, depth: 10.0}
  mass: 2.8472e6
  centre_of_gravity: [0.0, 0.0, 4.0]
  radii_of_gyration: [3.5, 25.0, 25.0]
  added_mass: {heave: 2.8e6, roll: 1.0e7, pitch: 1.8e9}
  damping:
    linear: {surge: 1.0e5, heave: 1.0e6, pitch: 5.0e8, yaw: 1.0e8}
    roll_damping_ratio: 0.05
simulation:
  duration: 60.0
  output_interval: 0.2
