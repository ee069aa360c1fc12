# 3D channel for speed measurements (bench/fluid/speed.sh): Poiseuille-type flow in a square duct,
# peak inflow 0.45 m/s as in the DFG 3D-1Z benchmark (mean 0.2 m/s), nu = 1e-3 m^2/s,
# ~1e5 nodes at the default size. Not a validation case: the quantity checked is the speed.
mesh:
  file: channel-3d.geo
  size: 0.0125       # m: about 92k nodes, 500k tetrahedra
fluid:
  density: 1.0
  kinematic_viscosity: 1.0e-3
boundary_conditions:
  - {tag: inlet, type: velocity, profile: parabolic, value: 0.45, direction: [1, 0, 0],
     ramp: {type: cosine, duration: 0.5}}
  - {tag: walls, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  scheme: ssp_rk3
  safety: 0.9
  end_time: 0.5
  max_steps: 200     # a speed sample, not a converged flow
pressure_solver:
  type: amg_cg
  tolerance: 1.0e-8
output:
  every: 0
  qoi_every: 10
quantities:
  probes:
    - {name: centre, x: [0.75, 0.205, 0.205]}
