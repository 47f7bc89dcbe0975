# yaml-language-server: $schema=../../schemas/thrusters.schema.json
# Reference 6-thruster configuration of study T (Sanchez Pena, Alonso,
# Anigstein 2000), SPEC §2.6. On the 2 m cube with the CoM at the centre this
# geometry gives exactly
#   A_ref = [[-1, 1, -1, 1, 0, 0], [0, 0, 0, 0, 1, -1], [-1, 1, 1, -1, 0, 0]].
# Thruster data: study T Table 5 (10 N, 3 ms). Table 5 also prints
# Isp = 2845 N*s/kg and mdot = 3.5 g/s, which disagree by 0.4 %
# (10 N / 2845 = 3.515 g/s); study T's fuel (eq. 7) uses mdot, so we give mdot.
# Control: Table 6 (t_s = 0.2 s, K = 600 N*m/rad).
name: reference-6
source: "study T / Sanchez Pena, Alonso, Anigstein (2000); SPEC 2.6"
body:
  size: [2 m, 2 m, 2 m]
  frame_origin: body_centre      # body frame origin at the cube's geometric centre (study T)
com: [0, 0, 0]
control:
  period: 0.2 s
  gain: 600                      # N*m/rad
plume_half_angle: 15 deg
thruster_defaults:
  max_thrust: 10 N
  mass_flow: 3.5 g/s
  min_on_time: 3 ms
thrusters:
  - {name: T1, position: [-1, -1, 1], direction: [0, 1, 0]}
  - {name: T2, position: [1, -1, -1], direction: [0, 1, 0]}
  - {name: T3, position: [1, -1, 1], direction: [0, 1, 0]}
  - {name: T4, position: [-1, -1, -1], direction: [0, 1, 0]}
  - {name: T5, position: [0, 0, 1], direction: [1, 0, 0]}
  - {name: T6, position: [0, 0, -1], direction: [1, 0, 0]}
appendages:
  # Solar array wings on the north/south (+-Y) walls, 2.5 m x 2 m each, in the XZ plane... shown, not used by the allocation.
  - {name: north_array, center: [0, 3.5, 0], half_edge_u: [0, 0, 0], half_edge_v: [0, 0, 1]}
  - {name: south_array, center: [0, -3.5, 0], half_edge_u: [0, 2.5, 0], half_edge_v: [0, 0, 1]}
