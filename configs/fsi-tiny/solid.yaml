# fsi-tiny, solid side: the FSI3 flag (St Venant-Kirchhoff, mu = 2 MPa, nu = 0.4) on a coarse
# tri6 mesh, half the fluid's size near the flag (2:1).
mesh:
  file: ../turek-hron-fsi3/solid.geo
  size: 0.01
material:
  law: st_venant_kirchhoff
  density: 1000
  mu: 2.0e6
  lambda: 8.0e6
boundary_conditions:
  - {type: fixed, tag: clamped}
analysis: dynamic
time:
  end_time: 0.05
points:
  - {name: A, x: [0.6, 0.2]}
output:
  every: 0
  qoi_every: 10
coupling:
  transport: {kind: mpmd}
  fluid_density: 1000
  safety: 0.5
