# yaml-language-server: $schema=../../schemas/thrusters.schema.json
# A 12-thruster GEO attitude-control set: two redundant branches (A, B) of six
# 10 N thrusters on study T's 2 m cube. Derived for satlayout (not from a
# published bus), following the pattern of GEO platforms: attitude thrusters
# on the anti-Earth (-Z) face and low on the east/west (+-X) walls, none
# firing its plume toward the solar arrays on the north/south (+-Y) walls.
#  - 4 per branch at the corners of the -Z face, thrust +Z (exhaust -Z, away
#    from the spacecraft): torques (y, -x, 0), +-X and +-Y roll/pitch.
#  - 2 per branch low on one side wall (branch A east, branch B west),
#    exhaust outward, canted 10 deg down toward -Z: yaw (+-Z) with some pitch.
# Each branch alone positively spans the torque space (single-branch
# operation after a branch failure); the two branches use slightly different
# corner positions. CoM: nominal at the centre and a second, offset one
# (propellant depleted, +-5 cm) to analyse.
name: geo-12
source: "satlayout example, derived as described in this header"
body:
  size: [2 m, 2 m, 2 m]
  frame_origin: body_centre
com:
  - [0, 0, 0]
  - [0.05, -0.03, 0.05]
# Study T's satellite (SPEC 2.6): about 900 kg, CoM at the cube's centre,
# principal axes along the body axes. Used by `thrusters simulate`.
mass_properties:
  mass: 900 kg
  com: [0, 0, 0]
  inertia: [[1218.6, 0, 0], [0, 442.2, 0], [0, 0, 1429.4]]   # kg*m^2, about the CoM
control:
  period: 0.2 s
  gain: 600
plume_half_angle: 15 deg
thruster_defaults:
  max_thrust: 10 N
  mass_flow: 3.5 g/s
  min_on_time: 3 ms
thrusters:
  # Branch A
  - {name: A1, position: [0.9, 0.7, -1], direction: [0, 0, 1]}
  - {name: A2, position: [-0.9, 0.7, -1], direction: [0, 0, 1]}
  - {name: A3, position: [-0.9, -0.7, -1], direction: [0, 0, 1]}
  - {name: A4, position: [0.9, -0.7, -1], direction: [0, 0, 1]}
  - {name: A5, position: [1, 0.8, -0.8], alpha: 0 deg, beta: 170 deg}   # d = (-cos 10, 0, sin 10)
  - {name: A6, position: [1, -0.8, -0.8], alpha: 0 deg, beta: 170 deg}
  # Branch B
  - {name: B1, position: [0.7, 0.9, -1], direction: [0, 0, 1]}
  - {name: B2, position: [-0.7, 0.9, -1], direction: [0, 0, 1]}
  - {name: B3, position: [-0.7, -0.9, -1], direction: [0, 0, 1]}
  - {name: B4, position: [0.7, -0.9, -1], direction: [0, 0, 1]}
  - {name: B5, position: [-1, 0.8, -0.8], alpha: 0 deg, beta: 10 deg}   # d = (cos 10, 0, sin 10)
  - {name: B6, position: [-1, -0.8, -0.8], alpha: 0 deg, beta: 10 deg}
appendages:
  - {name: north_array, center: [0, 4, 0], half_edge_u: [0, 3, 0], half_edge_v: [0, 0, 1]}
  - {name: south_array, center: [0, -4, 0], half_edge_u: [0, 3, 0], half_edge_v: [0, 0, 1]}
