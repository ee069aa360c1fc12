# Elastic constants given twice (mu/lambda and young/poisson).
mesh:
  file: bar.msh
material:
  law: st_venant_kirchhoff
  density: 1000
  mu: 0.5e6
  lambda: 2.0e6
  young: 1.4e6
  poisson: 0.4
body_force: [0, -2]
boundary_conditions:
  - {type: fixed, tag: clamped}
analysis: static
load_stepping:
  steps: 1
