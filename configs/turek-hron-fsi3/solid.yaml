# Turek-Hron FSI3, solid side (README.md): the elastic flag, St Venant-Kirchhoff, plane strain,
# rho_s = 1000 kg/m^3 (= rho_f), nu_s = 0.4, mu_s = 2 MPa (E = 5.6 MPa), clamped to the cylinder.
# In FSI mode (seed Algorithm 1) the flag moves with the fluid velocity interpolated at its nodes.
# Its mesh is about twice as fine as the fluid's near the flag (seed sec. 2.3.2, the 2:1 rule).
mesh:
  file: solid.geo
  size: 0.0025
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
  safety: 0.8      # dt = 0.8 h_min / c_s, the critical step with a margin (a step well above it is caught: tests/fsi)
