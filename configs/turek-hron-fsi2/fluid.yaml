# Turek-Hron FSI2, fluid side (README.md): Re = 100, rho_f = 1000 kg/m^3, nu_f = 1e-3 m^2/s, mean
# inflow 1 m/s (parabolic, peak 1.5 m/s) ramped up over 2 s as Turek & Hron do. The immersed method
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
  - {tag: inlet, type: velocity, profile: parabolic, value: 1.5, ramp: {type: cosine, duration: 2.0}}
  - {tag: walls, type: no_slip}
  - {tag: cylinder, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  scheme: heun     # as turek-hron-fsi3: at the coupling's step, Heun is as accurate as SSP-RK3
  end_time: 15.0   # from rest; the large-amplitude flapping settles after about 10 s
pressure_solver:
  type: direct
output:
  every: 5000      # fluid.xdmf every 5000 steps (0.1 s at the automatic step)
  qoi_every: 10
coupling:
  transport: {kind: mpmd}
  flow_speed: 3.0  # m/s: twice the inflow peak, for the convective limit (the solid sets dt)
  body_boundaries: [cylinder]   # drag and lift: cylinder (its reaction) + flag (solid side)
  reference:       # Turek & Hron 2006, FSI2 (docs/references.md)
    tip_x_mean: -14.58e-3
    tip_x_amplitude: 12.44e-3
    tip_x_frequency: 3.8
    tip_y_mean: 1.23e-3
    tip_y_amplitude: 80.6e-3
    tip_y_frequency: 2.0
    drag_mean: 208.83
    drag_amplitude: 73.75
    drag_frequency: 3.8
    lift_mean: 0.88
    lift_amplitude: 234.2
    lift_frequency: 2.0
