# A leaflet-like plate in 3D (tet10): the speed scene of the solid (docs/performance.md, section
# "Solid: Turek-Hron CSM3 and a 3D plate"). 10 mm x 10 mm x 0.4 mm, clamped along one edge, a
# follower pressure of 10 mmHg on one face, released from rest; Neo-Hookean with the leaflet moduli
# G = 2.4 MPa, K = 1.6 MPa of Oks et al. 2022 (§3.2, Table 2). 24,804 tet10 cells at the default
# size: the solid size of Oks et al. 2022 (§2.4).
mesh:
  file: plate.geo
  size: 0.00024
material:
  law: neo_hookean
  density: 1000
  shear_modulus: 2.4e6
  bulk_modulus: 1.6e6
boundary_conditions:
  - {type: fixed, tag: attached}
  - {type: pressure, tag: loaded, value: 1333.2}
analysis: dynamic
time:
  dt: 1.0e-4
  end_time: 2.0e-3
linear_solver: umfpack
points:
  - {name: free_edge, x: [0.01, 0.005, 0.0004]}
output:
  every: 10
