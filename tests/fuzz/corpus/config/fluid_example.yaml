# The example config of the config tests (the text of fsi::test::example_yaml()).
mesh:
  file: channel.geo
time:
  dt: 1e-3
  t_end: 0.5
fluid:
  density: 1000
boundary_conditions:
  - tag: inlet
    type: velocity
    value: 2
  - tag: walls
    type: wall
