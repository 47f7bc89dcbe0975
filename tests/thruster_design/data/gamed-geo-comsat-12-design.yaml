# The thruster stage input of examples/geo-comsat.yaml's pipeline at commit bc5db7d
# (bus box, the five CoMs of the path, min_on_time drop) that wrote gamed-geo-comsat-12.yaml.
name: geo-comsat-12
source: satlayout design example (issue 12)
control:
  period: 0.2 s
  gain: 600
plume_half_angle: 15 deg
thruster_defaults:
  max_thrust: 10 N
  mass_flow: 3.5 g/s
  min_on_time: 3 ms
appendages:
  - {name: north_array, center: [0, 5 m, 1.45 m], half_edge_u: [0, 4 m, 0], half_edge_v: [0, 0, 1.2 m]}
  - {name: south_array, center: [0, -5 m, 1.45 m], half_edge_u: [0, 4 m, 0], half_edge_v: [0, 0, 1.2 m]}
design:
  thrusters: 12
  faces: [+x, -x, +z, -z]
  edge_margin: 0.1 m
  max_exhaust_angle: 60 deg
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
  min_on_time: drop
  optimizer: {algorithm: de, population: 50, generations: 300, threads: 1, seed: 1}
body:
  size: [1.7000285217420692, 1.4000285217420694, 2.8000000000000003]
  frame_origin: interface_centre
com:
  - [0.0008772046157224007, 0.0009255943146913901, 1.2789344035489703]
  - [0.0008772046157224007, 0.0009255943146913933, 1.2789344035489703]
  - [0.0011399262444931582, 0.0012028085946646197, 1.1731403551719373]
  - [0.0016273006486527705, 0.001717068289074391, 1.1649530140957103]
  - [0.0028426901932141744, 0.002999503005466034, 1.473072295970192]
