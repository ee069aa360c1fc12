# The crashing input fuzz_gmsh found on 2026-12-17 (a $Nodes count the file cannot hold: reserve() ran out of memory).
mesh:
  file: fuzz_gmsh_huge_node_count.msh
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
