mesh: {file: channel.geo, size: 0.05}
fluid: {density: 1.2, kinematic_viscosity: 1.5e-5, viscous_form: symmetric}
initial_velocity: [0, 0]
boundary_conditions:
  - {tag: inlet, type: velocity, profile: parabolic, flow_rate: {fourier: {period: 1, a0: 1, cos: [0.5], sin: [0.1]}, ramp: {type: cosine, duration: 0.5}}}
  - {tag: walls, type: no_slip}
  - {tag: top, type: slip}
  - {tag: outlet, type: pressure, value: 0, ramp: {type: linear, duration: 1}}
time: {scheme: ssp_rk3, safety: 0.5, dt_max: 1e-3, end_time: 1, max_steps: 10}
pressure_solver: {type: amg_cg, tolerance: 1e-8, max_iterations: 100, log_every_solve: false}
output: {every: 5, qoi_every: 1, vorticity: true}
quantities:
  forces:
    - {name: body, boundaries: [walls], reference_velocity: 1, reference_length: 0.1, drag_direction: [1, 0], lift_direction: [0, 1]}
  probes:
    - {name: front, x: [0.1, 0.2]}
    - {name: back, x: [0.3, 0.2]}
  pressure_difference: [front, back]
  references:
    - {key: drag_coefficient, value: 5.57}
  analysis: {type: periodic, signal: lift_coefficient, periods: 3, tolerance: 0.01}
stability: {max_speed: 10, max_kinetic_energy: 100}
