# Poisson ratio 0.5: incompressible, outside the compressible laws.
mesh:
  file: bar.msh
material:
  law: st_venant_kirchhoff
  density: 1000
  young: 1.4e6
  poisson: 0.5
body_force: [0, -2]
boundary_conditions:
  - {type: fixed, tag: clamped}
analysis: static
load_stepping:
  steps: 1
