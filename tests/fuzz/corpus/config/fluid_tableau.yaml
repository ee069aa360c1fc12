mesh: {file: square.msh}
fluid: {density: 1, kinematic_viscosity: 0.01}
boundary_conditions:
  - {tag: inlet, type: velocity, value: 1, direction: [1, 0]}
  - {tag: walls, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  tableau: {a: [0, 0, 1, 0], b: [0.5, 0.5], c: [0, 1], order: 2}
  dt: 0.01
  end_time: 0.02
