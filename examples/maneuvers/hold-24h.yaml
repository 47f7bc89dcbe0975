# yaml-language-server: $schema=../../schemas/maneuver.schema.json
# 24 h station-keeping attitude hold at GEO, inertially fixed (the nadir
# turns once a sidereal day in the body frame), under gravity gradient and
# solar radiation pressure on the solar arrays, at study T's t_s = 0.2 s and
# K = 600 N*m/rad, with a 0.05 deg dead band. The Sun starts along +X_N
# (sun_angle 90 deg), face-on to the arrays' +-X normals, at the winter solstice.
name: hold-24h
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
  - {type: hold, duration: 24 h, label: "24 h hold"}
settling_band: 0.1 deg
monte_carlo: {inertia: 0.05, com: 1 cm, misalignment: 0.5 deg, thrust: 0.02}
