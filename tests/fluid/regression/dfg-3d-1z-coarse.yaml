# Reference of the regression test fluid_regression_dfg_3d_1z (tests/fluid/program_tests.sh): the
# summary of the coarsest dfg-3d-1z level, produced by this code with
#   fluid configs/dfg-3d-1z/fluid.yaml --set mesh.size=0.02   (1 rank; 2 ranks agree to 1e-12)
# on 2026-12-18, Gmsh 4.8.4, GCC 12, Release. Regenerate it the same way when a change of the
# numerics is intended, and say why in the commit.
drag_coefficient: 6.756964162499059
lift_coefficient: -0.004457591238019156
pressure_difference: 0.17524683699652654
kinetic_energy: 0.013117903731507006
steps: 385
nodes: 3225
