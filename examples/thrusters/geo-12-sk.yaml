# yaml-language-server: $schema=../../schemas/thrusters.schema.json
# geo-12 (examples/thrusters/geo-12.yaml) made able to keep station: its
# four side-wall yaw thrusters (A5, A6, B5, B6) are moved to mid-height of
# the east/west walls and canted 20 deg from the north/south axis, so that a
# pair on opposite walls gives a north (or south) force with no torque about
# the centre and efficiency cos 20 deg = 0.94, and a pair on one wall an east
# (or west) force at efficiency sin 20 deg = 0.34 (the east-west ΔV is small).
# geo-12 itself cannot burn north or south at all (every thrust lies in its XZ
# plane, docs/propulsion.md). Derived for satlayout, not a published bus.
#  - A1-A4, B1-B4: as geo-12, corners of the anti-Earth (-Z) face, thrust +Z.
#  - A5, B5: north burn (force -Y): A5 on the +X wall pushes (-sin 20, -cos 20, 0),
#    B5 on the -X wall (sin 20, -cos 20, 0); A6, B6 the south pair.
#    Exhaust 70 deg from the wall normal, away from both arrays (which lie in x = 0).
# The two branches are no longer independent for station keeping (each
# north or south pair has one thruster of each).
name: geo-12-sk
source: "satlayout example, derived from geo-12 as described in this header"
body:
  size: [2 m, 2 m, 2 m]
  frame_origin: body_centre
com:
  - [0, 0, 0]
  - [0.05, -0.03, 0.05]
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
  - {name: A5, position: [1, 0.8, 0], direction: [-0.3420201433, -0.9396926208, 0]}   # north, west wall-push
  - {name: A6, position: [1, -0.8, 0], direction: [-0.3420201433, 0.9396926208, 0]}   # south
  # Branch B
  - {name: B1, position: [0.7, 0.9, -1], direction: [0, 0, 1]}
  - {name: B2, position: [-0.7, 0.9, -1], direction: [0, 0, 1]}
  - {name: B3, position: [-0.7, -0.9, -1], direction: [0, 0, 1]}
  - {name: B4, position: [0.7, -0.9, -1], direction: [0, 0, 1]}
  - {name: B5, position: [-1, 0.8, 0], direction: [0.3420201433, -0.9396926208, 0]}   # north, east wall-push
  - {name: B6, position: [-1, -0.8, 0], direction: [0.3420201433, 0.9396926208, 0]}   # south
appendages:
  # As in geo-12; +Y is south in the normal attitude (docs/attitude-simulation.md).
  - {name: south_array, center: [0, 4, 0], half_edge_u: [0, 3, 0], half_edge_v: [0, 0, 1]}
  - {name: north_array, center: [0, -4, 0], half_edge_u: [0, 3, 0], half_edge_v: [0, 0, 1]}
