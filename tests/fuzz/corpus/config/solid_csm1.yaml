# Turek-Hron CSM1: the elastic flag under its own weight, static (Turek & Hron 2006; docs/references.md).
# St Venant-Kirchhoff, plane strain, rho_s = 1000 kg/m^3, nu = 0.4, mu = 0.5 MPa, g = 2 m/s^2.
# Validated at this resolution (docs/validation.md, section Solid): target <= 1 % on u(A).
mesh:
  file: flag.geo
  size: 0.005
material:
  law: st_venant_kirchhoff
  density: 1000
  mu: 0.5e6
  lambda: 2.0e6
body_force: [0, -2]
boundary_conditions:
  - {type: fixed, tag: clamped}
analysis: static
load_stepping:
  steps: 2
points:
  - {name: tip, x: [0.6, 0.2]}
references:
  - {key: tip_displacement_x, value: -7.187e-3}
  - {key: tip_displacement_y, value: -66.10e-3}
