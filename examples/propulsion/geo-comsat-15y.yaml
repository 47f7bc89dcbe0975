# yaml-language-server: $schema=../../schemas/mission-profile.schema.json
# A 15-year GEO communication satellite at 30°E: its propulsion mission
# profile, the input of the lifetime propellant budget (docs/propulsion.md).
# Values not from SPEC §5 are ASSUMED and marked so.
name: geo-comsat-15y
lifetime: 15 years
dry_mass: 1250 kg                       # ASSUMED: study L's bus with its 1495 kg of propellant is about 2.75 t at launch
station_keeping:
  longitude: 30 deg                     # east; Soop: 1.84 m/s/yr of east-west ΔV here
  box: {longitude: 0.05 deg, inclination: 0.05 deg}   # ASSUMED: the usual +-0.05 deg box
  inclination_drift: luni_solar         # or a constant rate, e.g. 0.85 deg/yr
  epoch: 2030.0                         # start of life (the Moon's node: the 18.6-year cycle's phase)
  north_south: {thrust: alternate, margin: 0.05}      # cycle from the box when not given
  east_west: {margin: 0.05}
  solar_pressure: {area: 45 m^2, coefficient: 1.3}    # ASSUMED: two 19.2 m^2 wings (geo-comsat.yaml) and the body
burns:
  min_on_time: drop
  max_parasitic_ratio: 0.1               # a CoM 5 cm off the pair's plane needs radial force to hold the roll
  samples: 5
apogee_raise: {delta_v: 1500 m/s, isp: 321 s, efficiency: 0.995, margin: 0.01}   # SPEC §5.1; 400 N engine ASSUMED
disposal: {raise: 300 km}               # SPEC §5.1: about 11 m/s
unloading: {momentum_per_day: 1.5 N*m*s, lever_arm: 1.0 m, efficiency: 0.9, threshold: 10 N*m*s, margin: 0.1}   # ASSUMED
attitude: {momentum_per_day: 0.2 N*m*s, lever_arm: 1.0 m, efficiency: 0.8}      # ASSUMED: slews and safe-mode reserve
maneuvers:
  - {name: relocation, delta_v: 6 m/s, direction: west, at: 7 years, margin: 0}   # ASSUMED: a move to a new slot and back
propellant:
  mixture_ratio: 1.65                   # SPEC §5.5
  density: {oxidiser: 1440 kg/m^3, fuel: 875 kg/m^3}
  ullage: 0.05
  residual: 0.02
  tanks: {oxidiser: 1, fuel: 1}
