# fsi-tiny-slab: configs/fsi-tiny (the Turek-Hron FSI3 geometry on coarse meshes) extruded into a
# 3D slab two fluid cells thick, slip walls on both z faces: the flow of the 2D scene is a solution,
# and the slab must move the flag as the 2D scene does (README.md, tests/fsi/slab_program_test.cpp).
mesh:
  file: fluid.geo
  size: 0.02
fluid:
  density: 1000
  kinematic_viscosity: 1.0e-3
boundary_conditions:
  - {tag: inlet, type: velocity, profile: parabolic, value: 3.0, ramp: {type: cosine, duration: 0.1}}
  - {tag: walls, type: no_slip}
  - {tag: cylinder, type: no_slip}
  - {tag: z_faces, type: slip}
  - {tag: outlet, type: traction_free}
time:
  scheme: ssp_rk3
  dt: 2.0e-5
  end_time: 0.006
pressure_solver:
  type: direct
output:
  every: 0
  qoi_every: 10
coupling:
  transport: {kind: mpmd}
  flow_speed: 6.0
  body_boundaries: [cylinder]
