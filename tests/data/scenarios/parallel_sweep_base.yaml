# Base of parallel_sweep.yaml: a short run of the box barge with one crane hand-over and a
# heeling moment, so that the sweep's cases are quick even under ThreadSanitizer.
name: parallel-sweep-base
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  damping: {roll_damping_ratio: 0.1}
cargo:
  - {name: box1, mass: 30000.0, size: [12.0, 2.4, 2.6], centre_of_gravity: [0.0, 6.0, 11.3],
     load: {time: 0.5, duration: 1.0}}
loads:
  - {type: heeling_moment, value: {type: ramp, start: 0.0, duration: 1.0, to: 1.0e6}}
simulation: {duration: 3.0, output_interval: 0.5}
