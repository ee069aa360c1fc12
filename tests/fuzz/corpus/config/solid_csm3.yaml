# Turek-Hron CSM3: the elastic flag released from rest under gravity, dynamic
# (Turek & Hron 2006; docs/references.md). St Venant-Kirchhoff, plane strain, rho_s = 1000 kg/m^3,
# nu = 0.4, mu = 0.5 MPa, g = 2 m/s^2; undamped Newmark (trapezoidal rule).
# Validated at this resolution and step (docs/validation.md, section Solid): target <= 2 %.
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
analysis: dynamic
time:
  dt: 0.005
  end_time: 10.0
newmark: {beta: 0.25, gamma: 0.5}
statistics:
  periods: 1
points:
  - {name: tip, x: [0.6, 0.2]}
output:
  every: 20
references:
  - {key: tip_x_mean, value: -14.305e-3}
  - {key: tip_x_amplitude, value: 14.305e-3}
  - {key: tip_x_frequency, value: 1.0995}
  - {key: tip_y_mean, value: -63.607e-3}
  - {key: tip_y_amplitude, value: 65.160e-3}
  - {key: tip_y_frequency, value: 1.0995}
