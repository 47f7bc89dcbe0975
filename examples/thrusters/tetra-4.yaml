# yaml-language-server: $schema=../../schemas/thrusters.schema.json
# Four thrusters at the corners of the anti-Earth (-Z) face of study T's
# 2 m cube, thrust +Z canted 20 deg tangentially, alternately clockwise and
# counter-clockwise. Their torque vectors are the vertices of a tetrahedron
# around the origin (they sum to zero), so they positively span R^3 with the
# minimum number of unilateral thrusters. Derived for satlayout (the 4-thruster
# case of study T's comparison; study T's optimised angles are not published).
name: tetra-4
source: "satlayout example, derived as described in this header"
body:
  size: [2 m, 2 m, 2 m]
  frame_origin: body_centre
com: [0, 0, 0]
control:
  period: 0.2 s
  gain: 600
plume_half_angle: 15 deg
thruster_defaults:
  max_thrust: 10 N
  mass_flow: 3.5 g/s
  min_on_time: 3 ms
thrusters:
  # tangential cant: d = cos20 * (0,0,1) + sin20 * s * (-y, x, 0)/|(x, y)|, s = +1 at C1, C3 and -1 at C2, C4
  - {name: C1, position: [0.9, 0.9, -1], direction: [-0.24184476, 0.24184476, 0.93969262]}
  - {name: C2, position: [-0.9, 0.9, -1], direction: [0.24184476, 0.24184476, 0.93969262]}
  - {name: C3, position: [-0.9, -0.9, -1], direction: [0.24184476, -0.24184476, 0.93969262]}
  - {name: C4, position: [0.9, -0.9, -1], direction: [-0.24184476, -0.24184476, 0.93969262]}
appendages:
  - {name: north_array, center: [0, 4, 0], half_edge_u: [0, 3, 0], half_edge_v: [0, 0, 1]}
  - {name: south_array, center: [0, -4, 0], half_edge_u: [0, 3, 0], half_edge_v: [0, 0, 1]}
