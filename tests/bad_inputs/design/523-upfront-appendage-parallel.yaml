# yaml-language-server: $schema=../../schemas/thruster-design.schema.json
# Study T's thruster design set-up (SPEC §2.6): 2 x 2 x 2 m cube, CoM at the
# geometric centre, 10 N thrusters with mdot = 3.5 g/s and t_min = 3 ms
# (Table 5), t_s = 0.2 s and K = 600 N*m/rad (Table 6), DE with 400
# generations, study T's weighted fitness K1 error + K2 e_min + K3 sum t_p
# with K1, K2, K3 = 100, -99, 12 (Table 7). Study T does not print its demand
# torques; we use 5 N*m about +-X, +-Y, +-Z and along the eight cube
# diagonals (14 demands), which the reference configuration attains.
# Design space: 6 thrusters, any face, exhaust up to 90 deg from the face
# normal (tangential firing allowed, as the reference does), no edge margin
# (study T's eq. 20: -1 <= r <= 1 m), mirror pairs about the z = 0 plane
# (the reference is symmetric so), the reference seeded into the
# population, and an NLopt polish of the best individual. Every demand is
# judged on the pulses fired: a command below t_min is not fired and the
# demand is allocated again without that thruster (min_on_time:
# reallocate). Study T gives no solar-array geometry, so no plume keep-out
# here. What each of these choices is worth: docs/thruster-design.md.
name: study-t
source: "study T (SPEC 2.6); demands chosen for satlayout"
body:
  size: [2 m, 2 m, 2 m]
  frame_origin: body_centre
com: [0, 0, 0]
control:
  period: 0.2 s
  gain: 600
plume_half_angle: 15 deg
appendages:
  - {name: A, center: [0, 3 m, 0], half_edge_u: [0, 1 m, 0], half_edge_v: [0, 0, 1 m]}
  - {name: B, center: [0, -3 m, 0], half_edge_u: [0, 1 m, 0], half_edge_v: [0, 2 m, 0]}
thruster_defaults:
  max_thrust: 10 N
  mass_flow: 3.5 g/s
  min_on_time: 3 ms
design:
  thrusters: 6
  faces: any
  edge_margin: 0 m
  max_exhaust_angle: 90 deg
  symmetry: z
  initial: [../../../examples/thrusters/reference-6.yaml]
  reference: ../../../examples/thrusters/reference-6.yaml
  demands:
    axes_and_diagonals: 5 N*m
  objective: study
  study_weights: {k1: 100, k2: -99, k3: 12}
  allocation: redistributed
  min_on_time: reallocate
  optimizer: {algorithm: de, population: 50, generations: 400, seed: 1, threads: 1, polish: true}
