# The valid base of the solid cases: a clamped bar of four tri6 cells under gravity, static.
mesh:
  file: bar.msh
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
  steps: 1
