# A three-parameter sweep (3 x 3 x 2 = 18 cases) that scripts/test.sh runs with --jobs 2
# under ThreadSanitizer (SHIPMOTION_SANITIZE=1): parallel cases must share nothing.
name: parallel-sweep
base: parallel_sweep_base.yaml
parameters:
  cargo[0].mass: [20000.0, 50000.0, 80000.0]
  cargo[0].centre_of_gravity: [[0.0, 6.0, 11.3], [0.0, -6.0, 11.3], [10.0, 0.0, 11.3]]
  loads[0].value.to: [1.0e6, -1.0e6]
