# Turek-Hron CSM1 as a 3D slab: the flag of configs/turek-hron-csm1 extruded one flag thickness in
# z, held at u_z = 0 on both z faces (plane strain), tet10. It must give the 2D scene's tip
# displacement: a check of the 3D solid (tet10 kinematics, the 3D St Venant-Kirchhoff law, the
# 3D body force) against the validated 2D one (docs/validation.md).
# St Venant-Kirchhoff, rho_s = 1000 kg/m^3, nu = 0.4, mu = 0.5 MPa, g = 2 m/s^2.
mesh:
  file: slab.geo
  size: 0.005
material:
  law: st_venant_kirchhoff
  density: 1000
  mu: 0.5e6
  lambda: 2.0e6
body_force: [0, -2, 0]
boundary_conditions:
  - {type: fixed, tag: clamped}
  - {type: fixed, tag: z_faces, components: [z]}
analysis: static
load_stepping:
  steps: 2
points:
  - {name: tip, x: [0.6, 0.2, 0.01]}
references:        # Turek & Hron 2006, CSM1 (docs/references.md): the 2D values
  - {key: tip_displacement_x, value: -7.187e-3}
  - {key: tip_displacement_y, value: -66.10e-3}
