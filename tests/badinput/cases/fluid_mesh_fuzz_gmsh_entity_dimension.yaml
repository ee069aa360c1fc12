# An input fuzz_gmsh found (binary .msh 4.1): an element block of triangles on an entity of "dimension" 3735554 set the mesh dimension, and the coordinate copy read past its buffer.
mesh:
  file: fuzz_gmsh_entity_dimension.msh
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
