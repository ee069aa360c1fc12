# DFG benchmark 3D-1Z (Schaefer & Turek 1996): steady flow around a cylinder in a square channel,
# Re = 20. rho = 1 kg/m^3, nu = 1e-3 m^2/s, inflow u = 16 U_m y z (H - y)(H - z) / H^4 with
# U_m = 0.45 m/s (mean 0.2 m/s), do-nothing outlet. Reported: drag and lift coefficients
# c = 2 F / (rho U_mean^2 D H) and the pressure difference
# p(0.45, 0.2, 0.205) - p(0.55, 0.2, 0.205).
# See README.md for how to run it and the measured values.
mesh:
  file: dfg-3d.geo
  size: 0.007        # m on the cylinder (the default level, README.md); it grades away (dfg-3d.geo)
fluid:
  density: 1.0
  kinematic_viscosity: 1.0e-3
boundary_conditions:
  # parabolic on a rectangle: the product of the parabolas over the tag's y and z extents
  - {tag: inlet, type: velocity, profile: parabolic, value: 0.45, direction: [1, 0, 0],
     ramp: {type: cosine, duration: 1.0}}
  - {tag: walls, type: no_slip}
  - {tag: cylinder, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  scheme: ssp_rk3
  safety: 0.9        # adaptive step: 0.9 x the estimated stable step
  end_time: 6.0      # s: by then c_D changes by < 3e-5 (relative) per second at h <= 10 mm
pressure_solver:
  type: direct       # 4.4x faster per step than amg_cg at 16k nodes on 2 ranks (README.md)
output:
  every: 0           # XDMF of the final state only
  qoi_every: 10
quantities:
  forces:
    - {name: cylinder, boundaries: [cylinder], reference_velocity: 0.2, reference_area: 0.041}
  probes:            # mesh nodes: dfg-3d.geo puts geometry points there
    - {name: front, x: [0.45, 0.2, 0.205]}
    - {name: back, x: [0.55, 0.2, 0.205]}
  pressure_difference: [front, back]
  analysis: {type: steady}
  references:        # Braack & Richter (2006), Computers & Fluids 35(4), 372-392 (README.md)
    - {key: drag_coefficient, value: 6.18533}
    - {key: lift_coefficient, value: 0.009401}
    - {key: pressure_difference, value: 0.171007}
