#include "satlayout/design/com_path.hpp"

#include "satlayout/bus/bus_conditions.hpp"
#include "satlayout/mass/mass_properties.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace satlayout::design {

std::vector<CoMPoint> com_path(const bus::BusSpec& spec, const bus::BusDesign& design, int orbit_points) {
  if (orbit_points < 2) throw std::invalid_argument("com_path: at least two orbit points");
  std::vector<CoMPoint> path;
  const auto& pose = design.best().pose;
  const auto add_point = [&](const std::string& label, double fill, bool deployed) {
    const auto mp =
        compute_mass_properties(bus::parts_at_fill(spec, design.config, design.layout, pose, fill, deployed));
    CoMPoint p{label, fill, deployed ? "deployed" : "stowed", mp.mass, {mp.com_B.x(), mp.com_B.y(), mp.com_B.z()}, {}};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) p.inertia[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = mp.inertia_C(r, c);
    path.push_back(p);
  };
  add_point("launch", 1.0, false);
  for (int k = 0; k < orbit_points; ++k) {
    const double fill = 1.0 - static_cast<double>(k) / (orbit_points - 1);
    add_point(k + 1 == orbit_points ? "end of life" : fmt::format("orbit, fill {:.3g}", fill), fill, true);
  }
  return path;
}

}  // namespace satlayout::design
