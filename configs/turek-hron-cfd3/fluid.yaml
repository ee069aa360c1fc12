# Turek & Hron (2006) CFD3: periodic flow around the rigid cylinder and flag at Re = 200.
# rho = 1000 kg/m^3, nu = 1e-3 m^2/s, parabolic inflow with mean 2 m/s (peak 3 m/s) ramped up as
# the benchmark does, (1 - cos(pi t / 2)) / 2 for t < 2 s; do-nothing outlet. Drag and lift on
# cylinder + flag (N per unit depth): mean = (max + min)/2, amplitude = (max - min)/2 over settled
# periods, frequency = 1 / period of the lift. See README.md.
mesh:
  file: turek-hron-cfd.geo
  size: 0.002        # m on the cylinder and the flag (validation resolution)
fluid:
  density: 1000.0
  kinematic_viscosity: 1.0e-3
boundary_conditions:
  - {tag: inlet, type: velocity, profile: parabolic, value: 3.0, direction: [1, 0],
     ramp: {type: cosine, duration: 2.0}}
  - {tag: walls, type: no_slip}
  - {tag: cylinder, type: no_slip}
  - {tag: flag, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  scheme: ssp_rk3
  safety: 0.9
  end_time: 12.0     # s: the lift amplitude settles to 0.5 % only after about 9 s
pressure_solver:
  type: direct
output:
  every: 0
  qoi_every: 10
quantities:
  forces:
    - {name: body, boundaries: [cylinder, flag]}
  analysis: {type: periodic, signal: lift, periods: 3, tolerance: 0.005}
  references:        # Turek & Hron 2006, CFD3 (docs/references.md)
    - {key: drag_mean, value: 439.45}
    - {key: drag_amplitude, value: 5.6183}
    - {key: lift_mean, value: -11.893}
    - {key: lift_amplitude, value: 437.81}
    - {key: frequency, value: 4.3956}
