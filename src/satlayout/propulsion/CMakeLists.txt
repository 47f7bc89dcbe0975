# GEO orbit, station keeping and the lifetime propellant budget (SPEC §5,
# docs/propulsion.md): drifts, manoeuvre plan, the burns of a thruster
# configuration through thrusters/ force-and-torque allocation and firing,
# the budget and the tanks.
satlayout_add_layer(propulsion
  SOURCES
  geo_orbit.cpp
  rocket_equation.cpp
  inclination_drift.cpp
  longitude_drift.cpp
  eccentricity_control.cpp
  station_keeping.cpp
  burn_table.cpp
  mission_profile.cpp
  mission_profile_reader.cpp
  propellant_budget.cpp
  DEPS satlayout_thrusters)
