# The design `satlayout thrusters optimize examples/thrusters/study-t.yaml`
# wrote (seed 1, DE 50 x 400 + polish) while the design error was that of the
# commanded thrusts (before issue 35): its commanded on-times sit at
# 0.0029999 s, just below t_min = 3 ms, and are dropped, so 13 of the 14
# demands are missed after firing (+X by 0.33 N*m). Kept as the test case
# of design_evaluation_test's "never better than fired" check.
name: "study-t-optimised"
source: "satlayout thrusters optimize, algorithm de, seed 1"
body:
  size: [2, 2, 2]  # m
  frame_origin: body_centre
com:  # m
  - [0, 0, 0]
control:
  period: 0.2  # s
  gain: 600  # N*m/rad
plume_half_angle: 0.2617993877991494  # rad
thrusters:  # position m, direction unit (force on the body), max_thrust N, isp N*s/kg, min_on_time s
  - {name: "T1", position: [-1, 1, -1], direction: [-0.8307021036018908, -0.38091290854455495, 0.4060041516727643], max_thrust: 10, isp: 2857.142857142857, min_on_time: 0.003}
  - {name: "T2", position: [-1, 1, 1], direction: [-0.8307021036018908, -0.38091290854455495, -0.4060041516727643], max_thrust: 10, isp: 2857.142857142857, min_on_time: 0.003}
  - {name: "T3", position: [1, 1, 1], direction: [0.8200011882207475, -0.44224966620487755, -0.36333632361523704], max_thrust: 10, isp: 2857.142857142857, min_on_time: 0.003}
  - {name: "T4", position: [1, 1, -1], direction: [0.8200011882207475, -0.44224966620487755, 0.36333632361523704], max_thrust: 10, isp: 2857.142857142857, min_on_time: 0.003}
  - {name: "T5", position: [-0.07418982448152894, -1, -1], direction: [-0.0398316563779924, -0.7050690553371052, 0.7080191144003299], max_thrust: 10, isp: 2857.142857142857, min_on_time: 0.003}
  - {name: "T6", position: [-0.07418982448152894, -1, 1], direction: [-0.0398316563779924, -0.7050690553371052, -0.7080191144003299], max_thrust: 10, isp: 2857.142857142857, min_on_time: 0.003}
