#include "satlayout/mass/parts_reader.hpp"

#include "satlayout/core/rotation.hpp"
#include "satlayout/core/vector_math.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <set>

namespace satlayout {

const MapDef& rotation_fields() {
  static const MapDef def{"rotation",
                          "a rotation part -> body: {axis, angle} or {matrix}",
                          {opt("axis", fields::vec3(dim::none), "rotation axis [x, y, z] in body axes (any length but 0)"),
                           opt("angle", fields::quantity(dim::angle), "rotation angle about axis [rad; \"45 deg\"]"),
                           opt("matrix", fields::mat3(dim::none), "rotation matrix part -> body, 3 rows (orthonormal, det +1)")}};
  return def;
}

namespace {

const MapDef& inertia_components_fields() {
  const auto moment = [](const char* what) { return std::string(what) + " [kg*m^2]"; };
  static const MapDef def{"inertia_components",
                          "an inertia tensor about the part's CoM in part axes, by components",
                          {req("xx", fields::quantity(dim::inertia), moment("Ixx")),
                           req("yy", fields::quantity(dim::inertia), moment("Iyy")),
                           req("zz", fields::quantity(dim::inertia), moment("Izz")),
                           opt("xy", fields::quantity(dim::inertia), moment("product Ixy (positive-sum form; default 0)")),
                           opt("yz", fields::quantity(dim::inertia), moment("product Iyz (positive-sum form; default 0)")),
                           opt("xz", fields::quantity(dim::inertia), moment("product Ixz (positive-sum form; default 0)"))}};
  return def;
}

}  // namespace

const MapDef& part_fields() {
  static const MapDef def{
      "part",
      "one part: a solid, panel, point mass or given inertia at a position",
      {req("name", fields::name(), "unique name of the part"),
       req("shape", fields::choice({"box", "cylinder", "panel", "hollow_cylinder", "point", "given"}),
           "box, cylinder, panel, hollow_cylinder, point or given (inertia)"),
       req("mass", fields::quantity(dim::mass).positive(), "mass [kg]"),
       req("position", fields::vec3(dim::length), "CoM of the part in body axes [x, y, z] [m]"),
       opt("rotation_deg", fields::angle_deg(), "rotation about body Z [deg unless a unit is given]; default 0"),
       opt("rotation", fields::map(rotation_fields()), "rotation part -> body: {axis, angle} or {matrix}"),
       opt("size", fields::vec3(dim::length), "box or panel edges [a, b, h] along part x, y, z [m] (a panel's h may be 0)"),
       opt("radius", fields::quantity(dim::length).positive(), "outer radius [m] (cylinder, hollow_cylinder)"),
       opt("inner_radius", fields::quantity(dim::length).non_negative(), "inner radius [m] (hollow_cylinder), below radius"),
       opt("height", fields::quantity(dim::length).positive(), "height along part z [m] (cylinder, hollow_cylinder)"),
       opt("inertia", fields::one_of({fields::map(inertia_components_fields()), fields::mat3(dim::inertia)}),
           "inertia about the part's CoM in part axes [kg*m^2]: 3 rows or {xx, yy, zz, xy, yz, xz} (shape given)"),
       note_field()},
      "shape",
      {{"box", {"name", "shape", "mass", "position", "rotation_deg", "rotation", "size", "note"}, {"size"}},
       {"cylinder", {"name", "shape", "mass", "position", "rotation_deg", "rotation", "radius", "height", "note"},
        {"radius", "height"}},
       {"panel", {"name", "shape", "mass", "position", "rotation_deg", "rotation", "size", "note"}, {"size"}},
       {"hollow_cylinder",
        {"name", "shape", "mass", "position", "rotation_deg", "rotation", "radius", "inner_radius", "height", "note"},
        {"radius", "inner_radius", "height"}},
       {"point", {"name", "shape", "mass", "position", "note"}, {}},
       {"given", {"name", "shape", "mass", "position", "rotation_deg", "rotation", "inertia", "note"}, {"inertia"}}}};
  return def;
}

const FieldType& parts_list_type() {
  static const FieldType t =
      fields::list(fields::map(part_fields())).items(1, std::nullopt, "must list at least one part");
  return t;
}

const MapDef& parts_file_fields() {
  static const MapDef def{"parts_file",
                          "a parts file (satlayout massprops)",
                          {req("parts", parts_list_type(), "the parts; names unique"),
                           opt("description", fields::text(), "free text")}};
  return def;
}

namespace {

Eigen::Vector3d positive_size(const SpecNode& node, bool thickness_may_be_zero) {
  const auto size_node = node.at("size");
  const Eigen::Vector3d s = size_node.vec3(dim::length);
  for (int k = 0; k < 3; ++k) {
    const bool ok = (k == 2 && thickness_may_be_zero) ? s[k] >= 0 : s[k] > 0;
    if (!ok) size_node.fail(thickness_may_be_zero ? "a and b must be positive and h not negative (m)"
                                                  : "every side must be positive (m)");
  }
  return s;
}

Eigen::Matrix3d read_given_inertia(const SpecNode& node) {
  const auto n = node.at("inertia");
  Eigen::Matrix3d I;
  if (n.is_map()) {
    n.allow_keys(inertia_components_fields());
    const double xy = n.quantity_or("xy", dim::inertia, 0);
    const double yz = n.quantity_or("yz", dim::inertia, 0);
    const double xz = n.quantity_or("xz", dim::inertia, 0);
    I << n.quantity("xx", dim::inertia), -xy, -xz,  //
        -xy, n.quantity("yy", dim::inertia), -yz,   //
        -xz, -yz, n.quantity("zz", dim::inertia);
  } else {
    I = n.mat3(dim::inertia);
  }
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
    n.fail("the inertia tensor must be symmetric");
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  const double tol = 1e-9 * scale;
  if (ev.minCoeff() < -tol) n.fail("the inertia tensor must be positive semi-definite");
  if (ev[2] > ev[0] + ev[1] + tol)
    n.fail("principal moments must satisfy the triangle inequality (I3 <= I1 + I2) of a real body");
  return I;
}

}  // namespace

Eigen::Matrix3d read_rotation(const SpecNode& map) {
  const auto deg = map.find("rotation_deg");
  const auto rot = map.find("rotation");
  if (deg && rot) rot->fail("give either rotation_deg or rotation, not both");
  if (deg) return rotation_about_z(deg->angle_deg());
  if (!rot) return Eigen::Matrix3d::Identity();
  rot->allow_keys(rotation_fields());
  if (rot->has("matrix")) {
    if (rot->has("axis") || rot->has("angle")) rot->fail("give either matrix or axis and angle");
    const auto mnode = rot->at("matrix");
    const Eigen::Matrix3d R = mnode.mat3(dim::none);
    // Written so that a NaN from huge entries fails the test too.
    if (!((R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-9) || !(R.determinant() > 0))
      mnode.fail("must be a proper rotation matrix (orthonormal, determinant +1, to 1e-9)");
    return R;
  }
  const auto axis_node = rot->at("axis");
  const auto axis = safe_normalized(axis_node.vec3(dim::none), 1e-12);
  if (!axis) axis_node.fail("the rotation axis must not be zero");
  return rotation_about_axis(*axis, rot->quantity("angle", dim::angle));
}

Part read_part(const SpecNode& node) {
  if (!node.is_map()) node.fail("each part must be a map");
  Part part;
  part.name = node.at("name").name();
  const std::string shape = node.allow_variant_keys(part_fields());

  part.mass = node.positive("mass", dim::mass);
  part.position_B = node.at("position").vec3(dim::length);
  part.dcm_BP = read_rotation(node);

  if (shape == "box") {
    part.shape = SolidBox{positive_size(node, false)};
  } else if (shape == "panel") {
    part.shape = ThinPanel{positive_size(node, true)};
  } else if (shape == "cylinder") {
    part.shape = SolidCylinder{node.positive("radius", dim::length), node.positive("height", dim::length)};
  } else if (shape == "hollow_cylinder") {
    HollowCylinder h{node.positive("radius", dim::length), node.non_negative("inner_radius", dim::length),
                     node.positive("height", dim::length)};
    if (!(h.inner_radius < h.outer_radius))
      node.at("inner_radius").fail(fmt::format("must be smaller than radius ({} m)", h.outer_radius));
    part.shape = h;
  } else if (shape == "point") {
    part.shape = PointMass{};
  } else {
    part.shape = GivenInertia{read_given_inertia(node)};
  }
  return part;
}

std::vector<Part> read_parts(const SpecNode& list_node) {
  const SpecNode list = list_node.typed(parts_list_type());
  std::vector<Part> parts;
  std::set<std::string> names;
  for (const auto& item : list.items()) {
    parts.push_back(read_part(item));
    if (!names.insert(parts.back().name).second)
      item.at("name").fail("duplicate part name (names must be unique)");
  }
  return parts;
}

std::vector<Part> read_parts_spec(const SpecNode& file_root) {
  const SpecNode root = file_root.typed(parts_file_fields());
  root.allow_keys(parts_file_fields());
  return read_parts(root.at("parts"));
}

std::vector<Part> read_parts_file(const std::string& path) { return read_parts_spec(load_spec_file(path)); }

}  // namespace satlayout
