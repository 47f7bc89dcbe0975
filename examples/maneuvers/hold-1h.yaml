# yaml-language-server: $schema=../../schemas/maneuver.schema.json
# The Monte Carlo case of the benchmark: the 24 h hold's disturbances and
# controller, for 1 h.
name: hold-1h
controller:
  preset: study_t
  damping_ratio: 0.7
  dead_band: 0.05 deg
  allocation: redistributed
  min_on_time: drop
disturbances:
  gravity_gradient: true
  solar_pressure: {reflectivity: 0.2, sun_declination: -23.44 deg, sun_angle: 90 deg}
sequence:
  - {type: hold, duration: 1 h, label: "1 h hold"}
settling_band: 0.1 deg
monte_carlo: {inertia: 0.05, com: 1 cm, misalignment: 0.5 deg, thrust: 0.02}
