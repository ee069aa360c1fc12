# The required material block is missing.
mesh:
  file: bar.msh
body_force: [0, -2]
boundary_conditions:
  - {type: fixed, tag: clamped}
analysis: static
load_stepping:
  steps: 1
