# Stored results of the `solid` program on shrunk Turek-Hron scenes, compared by
# tests/solid/test_program.cpp with |value - stored| <= absolute + relative |stored|.
# Produced by this code (build-solid, Release, 1 rank) on 2026-12-14 with:
#   solid configs/turek-hron-csm1/solid.yaml --set mesh.size=0.01
#   solid configs/turek-hron-csm3/solid.yaml --set mesh.size=0.01 --set time.dt=0.01 --set time.end_time=2.0
# Tolerances: relative 1e-6 is far above what round-off (another compiler or BLAS) and the Newton
# tolerance (|r| <= 1e-9 |r_0|) can move, and far below what a change of the discretisation moves
# (quadrature, element, time scheme, material: > 1e-4).
csm1_h0.01:
  relative_tolerance: 1.0e-6
  absolute_tolerance: 1.0e-12
  values:
    tip_displacement_x: -0.007136241226111998
    tip_displacement_y: -0.06583276216483007
    elements: 151
csm3_h0.01_dt0.01_t2:
  relative_tolerance: 1.0e-6
  absolute_tolerance: 1.0e-12
  values:
    tip_x_mean: -0.014483301099842824
    tip_x_amplitude: 0.014485051889881433
    tip_x_frequency: 1.0964139044131287
    tip_y_mean: -0.06443015486414791
    tip_y_amplitude: 0.06456733072799364
    tip_y_frequency: 1.0951359566924799
    elements: 151
    steps: 200
