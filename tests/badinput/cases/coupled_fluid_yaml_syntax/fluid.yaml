# A coupled scene whose fluid.yaml does not parse (an unclosed flow mapping): the fluid cannot
# even tell that it is coupled, while the solid waits for it to connect.
mesh: {file: ../coupled/fluid_square.msh
coupling:
  transport: {kind: mpmd}
