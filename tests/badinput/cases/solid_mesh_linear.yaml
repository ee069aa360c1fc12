# A linear (tri3) mesh for the P2 solid.
mesh:
  file: square.msh
material:
  law: st_venant_kirchhoff
  density: 1000
  mu: 0.5e6
  lambda: 2.0e6
body_force: [0, -2]
boundary_conditions:
  - {type: fixed, tag: inlet}
analysis: static
load_stepping:
  steps: 1
