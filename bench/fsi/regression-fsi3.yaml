# The Turek-Hron FSI3 tip figures this code gives at the default 5 mm level from rest to t = 5.5 s
# (`build/bin/fsirun turek-hron-fsi3 --set time.end_time=5.5`, commit 3647d44, 2026-12-19, 2 idle
# cores, 9 min 26 s), guarded by bench/fsi/regression.sh. Against Turek & Hron 2006
# (docs/references.md): ux mean -1.51 %, amplitude +2.45 %, frequency -2.63 %; uy mean -27.61 %,
# amplitude -1.99 %, frequency +0.13 % (docs/validation.md).
tip_x_mean: -0.0027307076611430554
tip_x_amplitude: 0.002591882670190657
tip_x_frequency: 10.613118654706458
tip_y_mean: 0.001071430859206357
tip_y_amplitude: 0.033696816154980144
tip_y_frequency: 5.306844546052104
# The same binary on the same mesh reproduces these to round-off (the Gmsh mesh is deterministic);
# the 5.5 s and the 8 s runs, whose statistics windows differ, agree within 0.3 % on each (the
# mean of uy: 1.071 against 1.074 mm). 0.5 % of each value is beyond that window effect: a figure
# that moves further is a change of the code's answer.
relative_tolerance: 0.005
