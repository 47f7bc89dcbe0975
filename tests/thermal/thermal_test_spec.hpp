#pragma once
// Small thermal models the tests of tests/thermal share.

#include "satlayout/thermal/thermal_model.hpp"

namespace satlayout::thermal::testing {

inline Radiator heat_pipe_panel(const std::string& name, BodyFace face, double area) {
  Radiator r;
  r.name = name;
  r.face = face;
  r.size = {area / 1.25, 1.25};
  r.area = area;
  r.surface = {0.80, 0.08, 0.22};
  r.max_temperature = 318.15;
  r.spreading_radius = 0.1;
  return r;
}

inline ThermalUnit unit_on(const std::string& name, const std::string& mount, double nominal, double safe,
                           double conductance = 5) {
  ThermalUnit u;
  u.name = name;
  u.mount = mount;
  u.thermal.dissipation = {{"nominal", nominal}, {"safe", safe}};
  u.thermal.operating = {263.15, 323.15};
  u.thermal.interface_conductance = conductance;
  return u;
}

// One radiator with one unit, no cavity, the sink at 0 K.
inline ThermalSpec one_panel_one_unit() {
  ThermalSpec s;
  s.cavity = false;
  s.space_temperature = 0;
  s.radiators.push_back(heat_pipe_panel("north", BodyFace::north, 2.0));
  s.units.push_back(unit_on("TWTA1", "north", 100, 20));
  return s;
}

}  // namespace satlayout::thermal::testing
