# yaml-language-server: $schema=../schemas/mission.schema.json
# The main job (README quick start): study L's GEO communication satellite
# through the whole design chain in one run:
#   satlayout design examples/geo-comsat.yaml --out out/example
# bus configuration and layout (examples/layout/geo-comsat.yaml, by
# reference) -> mass properties along the CoM path as the tanks empty ->
# 12 attitude thrusters optimised for least on-time about every CoM of that
# path -> capability at both ends -> closed loop at both ends -> one HTML
# report. Format: docs/design-pipeline.md. Values not from study L are
# ASSUMED and marked so.
name: geo-comsat
description: "study L's satellite (Table 4) with a 12-thruster attitude set"
seed: 1
bus: layout/geo-comsat.yaml             # the bus design file (docs/bus-design.md), relative to this file
budget:
  bus_runs: 4                           # detail-layout runs, seeds seed .. seed + 3 (the budget of the 3-minute main job)
com_points: 4                           # orbit points on the CoM path, fill 1 .. 0 (plus the launch point)
thrusters:                              # a thruster design file without body and com (the bus gives them)
  name: geo-comsat-12
  source: "satlayout design example (issue 12)"
  control:
    period: 0.2 s                       # ASSUMED: study T's control period
    gain: 600                           # N*m/rad, study T's K
  plume_half_angle: 15 deg              # ASSUMED
  thruster_defaults:
    max_thrust: 10 N                    # ASSUMED: 10 N bipropellant attitude thrusters (study T's data)
    mass_flow: 3.5 g/s
    min_on_time: 3 ms
  appendages:                           # the deployed solar arrays on the north/south walls (SRP and plume clearance)
    - {name: north_array, center: [0, 5 m, 1.45 m], half_edge_u: [0, 4 m, 0], half_edge_v: [0, 0, 1.2 m]}
    - {name: south_array, center: [0, -5 m, 1.45 m], half_edge_u: [0, 4 m, 0], half_edge_v: [0, 0, 1.2 m]}
  design:
    thrusters: 12
    faces: ["+x", "-x", "+z", "-z"]     # east/west walls, Earth and anti-Earth decks: never toward the arrays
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
    min_on_time: reallocate             # a pulse below t_min is not fired; the demand is allocated again without it (docs/thruster-design.md)
    optimizer: {algorithm: de, population: 50, generations: 300, threads: 1}
maneuvers:                              # simulated at launch and at end of life
  - maneuvers/slew-5deg.yaml
requirements:
  pointing_after_settling: 0.1 deg      # ASSUMED: GEO comsat antenna pointing budget share of the attitude loop
