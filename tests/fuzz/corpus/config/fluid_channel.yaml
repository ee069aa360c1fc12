# The valid base of the fluid cases: a channel on a 9-node square, two steps. Each bad case
# changes one thing of this file (see ../catalogue.txt).
mesh:
  file: square.msh
fluid:
  density: 1
  kinematic_viscosity: 0.01
boundary_conditions:
  - {tag: inlet, type: velocity, value: 1}
  - {tag: walls, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  dt: 0.01
  end_time: 0.02
