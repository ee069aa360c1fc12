# fsi-tiny-slab, solid side: the FSI3 flag (St Venant-Kirchhoff, mu = 2 MPa, nu = 0.4) of
# configs/fsi-tiny extruded over the fluid slab's thickness, tet10, 10 mm (half the fluid's size
# near the flag, 2:1), u_z = 0 on both z faces (plane strain, the 2D flag's state).
mesh:
  file: solid.geo
  size: 0.01
material:
  law: st_venant_kirchhoff
  density: 1000
  mu: 2.0e6
  lambda: 8.0e6
boundary_conditions:
  - {type: fixed, tag: clamped}
  - {type: fixed, tag: z_faces, components: [z]}
analysis: dynamic
time:
  dt: 2.0e-5
  end_time: 0.006
points:
  - {name: A, x: [0.6, 0.2, 0.02]}
output:
  every: 0
  qoi_every: 10
coupling:
  transport: {kind: mpmd}
  fluid_density: 1000
  safety: 0.5
