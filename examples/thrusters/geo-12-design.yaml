# yaml-language-server: $schema=../../schemas/thruster-design.schema.json
# A 12-thruster GEO attitude set designed for least on-time, robust to the
# CoM moving 60 mm along Z (propellant depletion) and single-failure
# tolerant at both CoMs (issue 8). Body, thrusters and arrays as in
# geo-12.yaml (study T's cube and thruster data); thrusters only on the
# east/west (+-X) walls and the Earth/anti-Earth (+-Z) decks, 10 cm from
# every edge, exhaust within 60 deg of the face normal, plume cones (15 deg)
# clear of the north/south (+-Y) solar arrays. Seeded with geo-12.yaml.
# Every demand is judged on the pulses fired (min_on_time: reallocate: a
# command below t_min is not fired, the demand is allocated again without it).
name: geo-12-design
source: "satlayout example (issue 8)"
body:
  size: [2 m, 2 m, 2 m]
  frame_origin: body_centre
com:
  - [0, 0, 0]
  - [0, 0, 0.06]
control:
  period: 0.2 s
  gain: 600
plume_half_angle: 15 deg
thruster_defaults:
  max_thrust: 10 N
  mass_flow: 3.5 g/s
  min_on_time: 3 ms
appendages:
  - {name: north_array, center: [0, 4, 0], half_edge_u: [0, 3, 0], half_edge_v: [0, 0, 1]}
  - {name: south_array, center: [0, -4, 0], half_edge_u: [0, 3, 0], half_edge_v: [0, 0, 1]}
design:
  thrusters: 12
  faces: ["+x", "-x", "+z", "-z"]
  edge_margin: 0.1 m
  max_exhaust_angle: 60 deg
  initial: [geo-12.yaml]
  demands:
    axes_and_diagonals: 5 N*m
  objective: fuel
  constraints:
    demand_tolerance: 1e-6 N*m
    pointing_budget: 4e-4 rad
    positive_spanning: true
    single_failure_tolerant: true
  com_aggregate: worst
  allocation: redistributed
  min_on_time: reallocate
  optimizer: {algorithm: de, population: 50, generations: 200, seed: 1, threads: 1}
