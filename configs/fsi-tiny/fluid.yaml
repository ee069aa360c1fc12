# fsi-tiny: the Turek-Hron FSI3 geometry on coarse meshes, for tests (seconds): the regression
# test and the stability tests of tests/fsi run it with --set overrides (README.md).
mesh:
  file: ../turek-hron-fsi3/fluid.geo
  size: 0.02
fluid:
  density: 1000
  kinematic_viscosity: 1.0e-3
boundary_conditions:
  - {tag: inlet, type: velocity, profile: parabolic, value: 3.0, ramp: {type: cosine, duration: 0.1}}
  - {tag: walls, type: no_slip}
  - {tag: cylinder, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  scheme: ssp_rk3
  end_time: 0.05
pressure_solver:
  type: direct
output:
  every: 0
  qoi_every: 10
coupling:
  transport: {kind: mpmd}
  flow_speed: 6.0
  body_boundaries: [cylinder]
