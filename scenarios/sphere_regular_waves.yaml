# The floating sphere of the Capytaine test data (radius 5 m, centre on the waterline, G 2 m
# below it, rho = 1000 kg/m^3, water 50 m deep; ../shared/reference/bem/SOURCES.md) in
# regular head waves of 8 s, with radiation memory and linear excitation from its BEM data.
# The BEM file is read in place from ../shared/reference beside the source tree (never
# copied into the project); without it the scenario stops with an error naming the file.
name: sphere-regular-waves
environment:
  water_density: 1000.0
  waves: {type: regular, amplitude: 0.2, period: 8.0, heading_deg: 0, water_depth: 50.0,
          ramp_time: 16.0}
vessel:
  hull: {type: sphere, radius: 5.0}
  mass: 2.618e5                 # rho (2/3) pi R^3: floats with its centre on the waterline
  centre_of_gravity: [0.0, 0.0, 3.0]
  radii_of_gyration: [3.0, 3.0, 3.0]
  surge_form_factor: -1         # no calm-water resistance: the linear model of the BEM data
  hydrodynamics:
    file: ../../shared/reference/bem/capytaine-sphere/sphere_hydrodynamics.nc
    format: capytaine
    body: 1
    radiation: state_space
    excitation: linear
    origin: [0.0, 0.0, 5.0]     # the BEM frame's origin in B: the sphere's centre
    rotation_centre: [0.0, 0.0, -2.0]
simulation:
  duration: 120.0
  output_interval: 0.1
