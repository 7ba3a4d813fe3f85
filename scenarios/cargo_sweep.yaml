# Cargo-mass sweep over the default demo: the paper's P = 20, 50, 80 t for the first
# container and two positions of the second (3 x 2 = 6 cases).
name: cargo-sweep
base: quay_loading.yaml
parameters:
  cargo[0].mass: [20000, 50000, 80000]
  cargo[1].centre_of_gravity: [[0.0, 6.0, 11.3], [0.0, -6.0, 11.3]]
reports: false
