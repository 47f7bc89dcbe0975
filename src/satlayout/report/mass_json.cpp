#include "satlayout/report/mass_json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace satlayout {

nlohmann::json to_json(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json to_json(const Eigen::Matrix3d& m) {
  auto rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

nlohmann::json to_json(const MassProperties& mp) {
  nlohmann::json j;
  j["mass"] = mp.mass;
  j["com"] = to_json(mp.com_B);
  j["inertia"] = to_json(mp.inertia_C);
  j["moments"] = {{"Ixx", mp.inertia_C(0, 0)}, {"Iyy", mp.inertia_C(1, 1)}, {"Izz", mp.inertia_C(2, 2)}};
  j["products"] = {{"Ixy", mp.products.xy}, {"Iyz", mp.products.yz}, {"Ixz", mp.products.xz}};
  j["products_convention"] = kProductsConvention;
  j["principal_moments"] = to_json(mp.principal_moments);
  j["principal_axes"] = to_json(mp.principal_axes);
  j["principal_axes_layout"] = "columns are the principal axes in body axes, in the order of principal_moments";
  j["principal_of_body_axis"] = {mp.principal_of_body_axis[0], mp.principal_of_body_axis[1],
                                 mp.principal_of_body_axis[2]};
  j["inertia_angles_rad"] = to_json(mp.inertia_angles_rad);
  j["units"] = {{"mass", "kg"}, {"com", "m"}, {"inertia", "kg*m^2"}, {"angles", "rad"}};
  j["frame"] = "body axes; inertia about the system CoM";
  return j;
}

nlohmann::json to_json(const Part& part) {
  nlohmann::json j;
  j["name"] = part.name;
  j["shape"] = shape_name(part.shape);
  j["mass"] = part.mass;
  j["position"] = to_json(part.position_B);
  const Eigen::Matrix3d& R = part.dcm_BP;
  const bool about_z = std::abs(R(2, 2) - 1.0) < 1e-12 && std::abs(R(0, 2)) < 1e-12 && std::abs(R(1, 2)) < 1e-12;
  if (!std::holds_alternative<PointMass>(part.shape)) {
    if (about_z)
      j["rotation_deg"] = std::atan2(R(1, 0), R(0, 0)) * 180.0 / std::numbers::pi;
    else
      j["rotation"] = {{"matrix", to_json(R)}};
  }
  std::visit(
      [&j](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, SolidBox> || std::is_same_v<T, ThinPanel>) {
          j["size"] = to_json(s.size);
        } else if constexpr (std::is_same_v<T, SolidCylinder>) {
          j["radius"] = s.radius;
          j["height"] = s.height;
        } else if constexpr (std::is_same_v<T, HollowCylinder>) {
          j["radius"] = s.outer_radius;
          j["inner_radius"] = s.inner_radius;
          j["height"] = s.height;
        } else if constexpr (std::is_same_v<T, GivenInertia>) {
          j["inertia"] = to_json(s.inertia_P);
        }
      },
      part.shape);
  return j;
}

std::string mass_properties_table(const MassProperties& mp) {
  std::string out;
  out += fmt::format("mass                {:14.6f} kg\n", mp.mass);
  out += fmt::format("CoM [m]             {:14.6f} {:14.6f} {:14.6f}\n", mp.com_B.x(), mp.com_B.y(), mp.com_B.z());
  out += "inertia about CoM, body axes [kg*m^2]\n";
  for (int r = 0; r < 3; ++r)
    out += fmt::format("                    {:14.6f} {:14.6f} {:14.6f}\n", mp.inertia_C(r, 0), mp.inertia_C(r, 1),
                       mp.inertia_C(r, 2));
  out += fmt::format("products [kg*m^2]   Ixy {:.6g}  Iyz {:.6g}  Ixz {:.6g}\n", mp.products.xy, mp.products.yz,
                     mp.products.xz);
  out += fmt::format("                    ({})\n", kProductsConvention);
  out += fmt::format("principal moments   {:14.6f} {:14.6f} {:14.6f}\n", mp.principal_moments[0],
                     mp.principal_moments[1], mp.principal_moments[2]);
  out += "principal axes (columns)\n";
  for (int r = 0; r < 3; ++r)
    out += fmt::format("                    {:14.9f} {:14.9f} {:14.9f}\n", mp.principal_axes(r, 0),
                       mp.principal_axes(r, 1), mp.principal_axes(r, 2));
  out += fmt::format("inertia angles [rad] x {:.6g}  y {:.6g}  z {:.6g}\n", mp.inertia_angles_rad[0],
                     mp.inertia_angles_rad[1], mp.inertia_angles_rad[2]);
  return out;
}

}  // namespace satlayout
