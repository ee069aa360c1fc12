# The valid base of the coupled cases: the 9-node channel of ../fluid_valid.yaml around a small
# clamped flag (solid.yaml), two steps.
mesh:
  file: fluid_square.msh
fluid:
  density: 1
  kinematic_viscosity: 0.01
boundary_conditions:
  - {tag: inlet, type: velocity, value: 0.1}
  - {tag: walls, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  end_time: 0.02
  max_steps: 2
coupling:
  transport: {kind: mpmd}
  flow_speed: 0.2
