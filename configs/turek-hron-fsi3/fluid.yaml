# Turek-Hron FSI3, fluid side (README.md): Re = 200, rho_f = 1000 kg/m^3, nu_f = 1e-3 m^2/s, mean
# inflow 2 m/s (parabolic, peak 3 m/s) ramped up over 2 s as Turek & Hron do. The immersed method
# (Oks et al. 2022, Algorithm 1): the fluid mesh covers the elastic flag, the rigid cylinder is cut
# out. Validation resolution: 5 mm near the flag (mesh.size), the solid 1.5x as coarse
# (solid.yaml).
mesh:
  file: fluid.geo
  size: 0.005
fluid:
  density: 1000
  kinematic_viscosity: 1.0e-3
boundary_conditions:
  - {tag: inlet, type: velocity, profile: parabolic, value: 3.0, ramp: {type: cosine, duration: 2.0}}
  - {tag: walls, type: no_slip}
  - {tag: cylinder, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  # Heun, not SSP-RK3: the coupled step is far below either tableau's convective limit, and at
  # 5 mm the two gave the same tip statistics to 0.2 % (nodal coupling) while Heun makes two
  # projections per step instead of three (docs/validation.md, "What we learned").
  scheme: heun
  end_time: 8.0    # from rest: the ramp ends at 2 s, the flag oscillates periodically after ~5 s
pressure_solver:
  type: direct
output:
  every: 5000      # fluid.xdmf every 5000 steps (0.1 s at the automatic step)
  qoi_every: 10
coupling:
  transport: {kind: mpmd}
  flow_speed: 6.0  # m/s: twice the inflow peak, for the convective limit (the solid sets dt)
  body_boundaries: [cylinder]   # drag and lift: cylinder (its reaction) + flag (solid side)
  reference:       # Turek & Hron 2006, FSI3 (docs/references.md)
    tip_x_mean: -2.69e-3
    tip_x_amplitude: 2.53e-3
    tip_x_frequency: 10.9
    tip_y_mean: 1.48e-3
    tip_y_amplitude: 34.38e-3
    tip_y_frequency: 5.3
    drag_mean: 457.3
    drag_amplitude: 22.66
    drag_frequency: 10.9
    lift_mean: 2.22
    lift_amplitude: 149.78
    lift_frequency: 5.3
