# A mesh whose $Nodes header claims 2^40 nodes (found by fuzz_gmsh: reserve() of an untrusted count).
mesh:
  file: square_huge_node_count.msh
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
