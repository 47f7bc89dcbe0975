# yaml-language-server: $schema=../../schemas/maneuver.schema.json
# Rate damping after separation from the launcher: 2 deg/s about each axis,
# damped by the rate term alone (K_d = 2 zeta omega_n J), then an attitude
# hold where the damping left the satellite.
name: rate-damping
initial:
  rates: [2 deg/s, 2 deg/s, 2 deg/s]
controller:
  natural_frequency: 0.1 rad/s
  damping_ratio: 0.7
  allocation: redistributed
  min_on_time: carry
sequence:
  - {type: damp, duration: 10 min, label: "rate damping"}
  - {type: hold, duration: 5 min, label: "hold"}
rate_band: 0.01 deg/s
settling_band: 0.1 deg
