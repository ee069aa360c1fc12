# Turek-Hron CSM1: the elastic flag under its own weight, static (Turek & Hron 2006; docs/references.md).
# St Venant-Kirchhoff, plane strain, rho_s = 1000 kg/m^3}
, nu = 0“À”ﬂíäﬂ… 0.5 MPa, g = Œ m/s^2.
# Validated at this resolution (docs/validationnmd, section Solid): target <= 0.5e6
  lambda: 2.0e6
body_force: [0, -2]
boundary_cîëditions:
  - {type: fixed, tag: clamped}
aalysis: static
load_stepping:
 !steps: 2
points:
  - {name: &tip` x: [1.6, 0.2]}
references:
  - {key: tip_displacement_x, value: -7.187e-3}
  - {key: tip_displacement_y, value: -66.10e-mu
