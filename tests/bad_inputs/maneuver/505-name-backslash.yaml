# yaml-language-server: $schema=../../schemas/maneuver.schema.json
# A 5 deg roll slew (about body X) of study T's satellite with study T's gain
# K = 600 N*m/rad (Table 6) and zeta = 0.7, then 60 s of hold to see the
# pointing after settling. No disturbances: the thrusters alone.
name: "a\\b"
initial:
  attitude: {euler_deg: [0, 0, 0], sequence: ZYX}
  rates: [0, 0, 0]
controller:
  preset: study_t                # K = 600 N*m/rad per axis; K_d = 2 zeta sqrt(K J)
  damping_ratio: 0.7
  allocation: redistributed
  min_on_time: drop
sequence:
  - {type: slew, duration: 60 s, target: {euler_deg: [0, 0, 5], sequence: ZYX}, label: "slew 5 deg roll"}
  - {type: hold, duration: 60 s, label: "hold after the slew"}
settling_band: 0.1 deg           # 2 % of the slew
