# DFG benchmark 2D-1 (Schaefer & Turek 1996): steady flow around a cylinder at Re = 20.
# rho = 1 kg/m^3, nu = 1e-3 m^2/s, parabolic inflow with U_m = 0.3 m/s (mean 0.2 m/s), do-nothing
# outlet. Reported: drag and lift coefficients c = 2 F / (rho U_mean^2 D) and the pressure
# difference p(0.15, 0.2) - p(0.25, 0.2). See README.md for how to run it and the expected values.
mesh:
  file: dfg-2d.geo
  size: 0.0015       # m on the cylinder (validation resolution; the mesh grades away from it)
fluid:
  density: 1.0
  kinematic_viscosity: 1.0e-3
boundary_conditions:
  - {tag: inlet, type: velocity, profile: parabolic, value: 0.3, direction: [1, 0],
     ramp: {type: cosine, duration: 1.0}}
  - {tag: walls, type: no_slip}
  - {tag: cylinder, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  scheme: ssp_rk3
  safety: 0.9        # adaptive step: 0.9 x the estimated stable step
  end_time: 8.0      # s: by then the drag changes by < 1e-6 per second
pressure_solver:
  type: direct
output:
  every: 0           # XDMF of the final state only
  qoi_every: 20
quantities:
  forces:
    - {name: cylinder, boundaries: [cylinder], reference_velocity: 0.2, reference_length: 0.1}
  probes:
    - {name: front, x: [0.15, 0.2]}
    - {name: back, x: [0.25, 0.2]}
  pressure_difference: [front, back]
  analysis: {type: steady}
  references:        # John & Matthies 2001 / Nabh 1998 (docs/references.md)
    - {key: drag_coefficient, value: 5.57953523384}
    - {key: lift_coefficient, value: 0.010618948146}
    - {key: pressure_difference, value: 0.11752016697}
