# Misspelt required key: kinematic_viscosity written kinematic_viscocity, and no other.
mesh:
  file: square.msh
fluid:
  density: 1
  kinematic_viscocity: 0.01
boundary_conditions:
  - {tag: inlet, type: velocity, value: 1}
  - {tag: walls, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  dt: 0.01
  end_time: 0.02
