# A solid config given to the fluid program.
mesh:
  file: bar.msh
material:
  law: st_venant_kirchhoff
  density: 1000
  mu: 0.5e6
  lambda: 2.0e6
