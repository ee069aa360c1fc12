# Turek-Hron FSI2, solid side (README.md): the elastic flag, St Venant-Kirchhoff, plane strain,
# rho_s = 10000 kg/m^3 (10 rho_f: the extra inertia rho_s - rho_f is carried on the solid side),
# nu_s = 0.4, mu_s = 0.5 MPa (E = 1.4 MPa), clamped to the cylinder. In FSI mode (Oks et al. 2022,
# Algorithm 1) the flag moves with the fluid velocity, coupled at the quadrature points of its
# cells (coupling.points below), with the solid mesh 1.5x as coarse as the fluid's (as turek-hron-
# fsi3; docs/validation.md, "What we learned"). Coupled at its nodes, twice as fine as the fluid
# (the 2:1 rule of Oks et al. 2022), the flag does not flap at 10 or 7.5 mm.
mesh:
  file: solid.geo
  size: 0.0075     # 1.5 x fluid.yaml mesh.size: keep the ratio when changing the level
material:
  law: st_venant_kirchhoff
  density: 10000
  mu: 0.5e6
  lambda: 2.0e6    # = 2 mu nu / (1 - 2 nu) for nu = 0.4
boundary_conditions:
  - {type: fixed, tag: clamped}
analysis: dynamic
time:
  end_time: 15.0   # must equal fluid.yaml time.end_time (checked in the handshake)
points:
  - {name: A, x: [0.6, 0.2]}   # the first point is the tip: tip_x, tip_y
output:
  every: 5000
  qoi_every: 10
coupling:
  transport: {kind: mpmd}
  fluid_density: 1000
  safety: 0.8      # of the smallest stable step, here the fluid-cell limit 0.65 h_f / c_s
  points: quadrature
  quadrature_degree: 6
