# Reference of the regression test fluid_regression_dfg_2d_1 (tests/fluid/program_tests.sh): the
# summary of a shrunk dfg-2d-1, produced by this code with
#   fluid configs/dfg-2d-1/fluid.yaml --set mesh.size=0.02 --set time.end_time=1.0   (1 rank)
# on 2026-12-14, Gmsh 4.8.4, GCC 12, Release. Regenerate it the same way when
# a change of the numerics is intended, and say why in the commit.
drag_coefficient: 5.635800058749182
lift_coefficient: 0.021556179162355214
pressure_difference: 0.10629342018142401
kinetic_energy: 0.023562190430179184
steps: 20
nodes: 396
