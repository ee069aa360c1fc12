# A condition on a boundary tag the mesh does not have (inflow).
mesh:
  file: square.msh
fluid:
  density: 1
  kinematic_viscosity: 0.01
boundary_conditions:
  - {tag: inflow, type: velocity, value: 1}
  - {tag: walls, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  dt: 0.01
  end_time: 0.02
