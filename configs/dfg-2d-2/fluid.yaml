# DFG benchmark 2D-2 (Schaefer & Turek 1996): periodic vortex shedding behind a cylinder at Re = 100.
# rho = 1 kg/m^3, nu = 1e-3 m^2/s, parabolic inflow with U_m = 1.5 m/s (mean 1 m/s), do-nothing
# outlet. Reported over settled shedding periods (detected from the lift, not hand-picked):
# drag_coefficient_max, lift_coefficient_max, strouhal = f D / U_mean. See README.md.
mesh:
  file: ../dfg-2d-1/dfg-2d.geo   # the same channel and cylinder as 2D-1
  size: 0.0015       # m on the cylinder (validation resolution)
fluid:
  density: 1.0
  kinematic_viscosity: 1.0e-3
boundary_conditions:
  - {tag: inlet, type: velocity, profile: parabolic, value: 1.5, direction: [1, 0],
     ramp: {type: cosine, duration: 1.0}}
  - {tag: walls, type: no_slip}
  - {tag: cylinder, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  scheme: ssp_rk3
  safety: 0.9
  end_time: 12.0     # s: shedding starts near t = 4 s from the asymmetry and settles by t = 8 s
pressure_solver:
  type: direct
output:
  every: 0
  qoi_every: 10
quantities:
  forces:
    - {name: cylinder, boundaries: [cylinder], reference_velocity: 1.0, reference_length: 0.1}
  probes:
    - {name: front, x: [0.15, 0.2]}
    - {name: back, x: [0.25, 0.2]}
  pressure_difference: [front, back]
  analysis: {type: periodic, signal: lift_coefficient, periods: 3, tolerance: 0.005}
  references:        # midpoints of the Schäfer & Turek 1996 intervals (docs/references.md)
    - {key: drag_coefficient_max, value: 3.23}
    - {key: lift_coefficient_max, value: 1.00}
    - {key: strouhal, value: 0.300}
