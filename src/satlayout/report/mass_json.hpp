#pragma once
// JSON form of mass properties and parts, shared by every command that
// reports them (massprops, layout results, the design report).

#include "satlayout/mass/mass_properties.hpp"
#include "satlayout/mass/part.hpp"

#include <nlohmann/json.hpp>

#include <span>

namespace satlayout {

nlohmann::json to_json(const Eigen::Vector3d& v);
nlohmann::json to_json(const Eigen::Matrix3d& m);  // list of rows

// {mass, com, inertia, moments, products, products_convention,
//  principal_moments, principal_axes (columns), inertia_angles_rad, units}
nlohmann::json to_json(const MassProperties& mp);

// One part in the input form (so that it can be read back).
nlohmann::json to_json(const Part& part);

// A human-readable table of mass properties.
std::string mass_properties_table(const MassProperties& mp);

}  // namespace satlayout
