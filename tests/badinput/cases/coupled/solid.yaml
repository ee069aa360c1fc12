# The valid base of the coupled cases: a flag of four tri6 cells inside the fluid square.
mesh:
  file: flag.msh
material:
  law: st_venant_kirchhoff
  density: 1000
  mu: 0.5e6
  lambda: 2.0e6
boundary_conditions:
  - {type: fixed, tag: clamped}
analysis: dynamic
time:
  end_time: 0.02
  max_steps: 2
coupling:
  transport: {kind: mpmd}
  fluid_density: 1
