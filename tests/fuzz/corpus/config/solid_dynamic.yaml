mesh: {file: bar.msh}
material: {law: neo_hookean, density: 1000, young: 1.4e6, poisson: 0.4}
body_force: [0, -2]
boundary_conditions:
  - {type: fixed, tag: clamped}
  - {type: displacement, tag: loaded, value: [0, -0.01], components: [y]}
  - {type: pressure, tag: top, value: 10}
analysis: dynamic
time: {dt: 0.005, end_time: 0.1, max_steps: 5}
newmark: {beta: 0.25, gamma: 0.5}
newton: {max_iterations: 20, residual_tolerance: 1e-10, verbose: true}
points:
  - {name: tip, x: [0.4, 0.05]}
output: {every: 2, qoi_every: 1}
