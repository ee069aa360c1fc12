# spring-cylinder-socket: the DFG 2D-1 channel flow (Re 20) around a cylinder that is not cut out
# of the mesh but immersed, held in place by springs: the outside solid program spring-body
# (coupler/tools/spring_body.cpp, POSIX sockets and the C++ standard library only) couples to
# this fluid over the TCP transport of docs/coupling-protocol.md. See README.md for the two
# commands that run it.
mesh:
  file: channel.geo
  size: 0.01         # m around the cylinder (the mesh grades to 4 h away from it)
fluid:
  density: 1.0
  kinematic_viscosity: 1.0e-3
boundary_conditions:
  - {tag: inlet, type: velocity, profile: parabolic, value: 0.3, direction: [1, 0],
     ramp: {type: cosine, duration: 1.0}}
  - {tag: walls, type: no_slip}
  - {tag: outlet, type: traction_free}
time:
  scheme: ssp_rk3
  dt: 0.01           # s, fixed: two separate jobs cannot agree on an automatic step
  end_time: 6.0      # s; spring-body must be given the same (--end-time), it ends the run
pressure_solver:
  type: direct
output:
  every: 0           # XDMF of the initial and the final state only
  qoi_every: 10
coupling:
  transport:
    kind: socket
    address_file: spring-cylinder.address  # relative to the working directory
  flow_speed: 0.45   # m/s: the largest speed expected (1.5 x the inlet peak, beside the body)
