# A list where a mapping (block) is expected.
mesh:
  file: square.msh
fluid: [1, 0.01]
boundary_conditions:
  - {tag: inlet, type: velocity, value: 1}
  - {tag: walls, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  dt: 0.01
  end_time: 0.02
