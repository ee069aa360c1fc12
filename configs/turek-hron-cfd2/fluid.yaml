# Turek & Hron (2006) CFD2: steady flow around the rigid cylinder and flag at Re = 100.
# rho = 1000 kg/m^3, nu = 1e-3 m^2/s, parabolic inflow with mean 1 m/s (peak 1.5 m/s) ramped up
# over 2 s; do-nothing outlet. Drag and lift on cylinder + flag (N per unit depth). See README.md.
mesh:
  file: ../turek-hron-cfd3/turek-hron-cfd.geo   # the same channel, cylinder and flag as CFD3
  size: 0.002
fluid:
  density: 1000.0
  kinematic_viscosity: 1.0e-3
boundary_conditions:
  - {tag: inlet, type: velocity, profile: parabolic, value: 1.5, direction: [1, 0],
     ramp: {type: cosine, duration: 2.0}}
  - {tag: walls, type: no_slip}
  - {tag: cylinder, type: no_slip}
  - {tag: flag, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  scheme: ssp_rk3
  safety: 0.9
  end_time: 10.0
pressure_solver:
  type: direct
output:
  every: 0
  qoi_every: 20
quantities:
  forces:
    - {name: body, boundaries: [cylinder, flag]}
  analysis: {type: steady}
  references:        # Turek & Hron 2006, CFD2 (docs/references.md)
    - {key: drag, value: 136.7}
    - {key: lift, value: 10.53}
