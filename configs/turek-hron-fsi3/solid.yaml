# Turek-Hron FSI3, solid side (README.md): the elastic flag, St Venant-Kirchhoff, plane strain,
# rho_s = 1000 kg/m^3 (= rho_f), nu_s = 0.4, mu_s = 2 MPa (E = 5.6 MPa), clamped to the cylinder.
# In FSI mode (Oks et al. 2022, Algorithm 1) the flag moves with the fluid velocity, here coupled
# at the quadrature points of its cells (coupling.points below; Griffith & Luo's immersed FE
# coupling): with it the solid mesh is 1.5x as COARSE as the fluid's near the flag. A solid finer
# than the fluid, or as fine, drifts (docs/validation.md, "What we learned"). The scheme of Oks et
# al. 2022, nodal coupling with the solid twice as fine (its 2:1 rule, §2.3.2), is
#   --set solid.coupling.points=nodes --set solid.mesh.size=0.0025
mesh:
  file: solid.geo
  size: 0.0075     # 1.5 x fluid.yaml mesh.size: keep the ratio when changing the level
material:
  law: st_venant_kirchhoff
  density: 1000
  mu: 2.0e6
  lambda: 8.0e6    # = 2 mu nu / (1 - 2 nu) for nu = 0.4
boundary_conditions:
  - {type: fixed, tag: clamped}
analysis: dynamic
time:
  end_time: 8.0    # must equal fluid.yaml time.end_time (checked in the handshake)
points:
  - {name: A, x: [0.6, 0.2]}   # the first point is the tip: tip_x, tip_y
output:
  every: 5000
  qoi_every: 10
coupling:
  transport: {kind: mpmd}
  fluid_density: 1000
  safety: 0.8      # dt = 0.8 x the smallest stable step (here the fluid-cell limit 0.65 h_f / c_s of the quadrature coupling; a step well above it is caught: tests/fsi)
  points: quadrature
  quadrature_degree: 6   # 12 points per tri6 cell: about 5 per fluid cell at 1.5:1
