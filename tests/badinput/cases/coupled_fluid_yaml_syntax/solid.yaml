# The valid solid of ../coupled, beside a fluid.yaml that does not parse.
mesh:
  file: ../coupled/flag.msh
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
