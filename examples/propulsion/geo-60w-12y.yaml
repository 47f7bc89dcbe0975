# yaml-language-server: $schema=../../schemas/mission-profile.schema.json
# A second satellite: 12 years at 60°W, luni-solar drift from 2035, its CoM
# path from a simple tank model (the 2 m cube frame of geo-12-sk.yaml).
# Values are ASSUMED unless they come from SPEC §5.
name: geo-60w-12y
lifetime: 12 years
dry_mass: 1400 kg                       # ASSUMED
station_keeping:
  longitude: -60 deg                    # 60°W; Soop: 1.47 m/s/yr of east-west ΔV
  box: {longitude: 0.07 deg, inclination: 0.07 deg}   # ASSUMED
  inclination_drift: luni_solar
  epoch: 2035.0
  north_south: {thrust: north, cycle: 21 day, margin: 0.03}
  east_west: {cycle: 14 day, margin: 0.03}
  solar_pressure: {area: 55 m^2, coefficient: 1.4}
burns: {min_on_time: carry, max_parasitic_ratio: 0.05, samples: 9}
apogee_raise: {delta_v: 1450 m/s, isp: 3140 N*s/kg, margin: 0.01}
disposal: {raise: 300 km}
unloading: {momentum_per_day: 2 N*m*s, lever_arm: auto, axis: [1, 0, 0], efficiency: 0.9, margin: 0.1}
propellant:
  mixture_ratio: 1.65
  density: {oxidiser: 1440 kg/m^3, fuel: 875 kg/m^3}
  ullage: 0.08
  residual: 0.025
center_of_mass:                         # body frame of the thruster configuration; CoM z from -7 mm (full) to -30 mm (empty)
  dry: [0, 0, -0.03 m]
  tanks:
    - {name: oxidiser, position: [0, 0, 0.3 m], load: 900 kg}
    - {name: fuel, position: [0, 0, -0.45 m], load: 550 kg}
