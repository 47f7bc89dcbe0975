#include "satlayout/harness/harness_geometry.hpp"

#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>

namespace satlayout::harness {
namespace {

constexpr double kOnFace = 1e-6;  // [m]

void check_on_face(const RoutingFace& f, const Eigen::Vector3d& p, const std::string& field, Violations& v) {
  const Eigen::Vector2d uv = f.local(p);
  if (std::abs(f.height(p)) > kOnFace || (uv.cwiseAbs() - f.size / 2).maxCoeff() > kOnFace)
    v.add(field, value_text(p), fmt::format("must lie on the face {} (within 1 um)", f.name));
}

void validate_face(const RoutingFace& f, const std::string& at, Violations& v) {
  if (f.name.empty()) v.add(at + ".name", "", "must not be empty");
  v.require_positive(at + ".size[0]", f.size.x(), "m");
  v.require_positive(at + ".size[1]", f.size.y(), "m");
  if (std::abs(f.u_B.norm() - 1) > 1e-9) v.add(at + ".u", value_text(f.u_B), "must be a unit vector");
  if (std::abs(f.v_B.norm() - 1) > 1e-9) v.add(at + ".v", value_text(f.v_B), "must be a unit vector");
  if (std::abs(f.u_B.dot(f.v_B)) > 1e-9) v.add(at + ".v", value_text(f.v_B), "must be normal to u");
}

}  // namespace

Eigen::Vector2d RoutingFace::local(const Eigen::Vector3d& p_B) const {
  const Eigen::Vector3d d = p_B - center_B;
  return {d.dot(u_B), d.dot(v_B)};
}

double RoutingFace::height(const Eigen::Vector3d& p_B) const { return (p_B - center_B).dot(u_B.cross(v_B)); }

Eigen::Vector3d RoutingFace::point(const Eigen::Vector2d& uv) const { return center_B + uv.x() * u_B + uv.y() * v_B; }

Eigen::Vector3d Portal::at(int face, double t) const {
  return face == face_a ? Eigen::Vector3d(a0_B + t * (a1_B - a0_B)) : Eigen::Vector3d(b0_B + t * (b1_B - b0_B));
}

double Portal::crossing_length(double t) const { return (at(face_a, t) - at(face_b, t)).norm() + extra_length; }

Portal shared_edge(std::string name, int face_a, int face_b, const Eigen::Vector3d& p0_B, const Eigen::Vector3d& p1_B) {
  return {std::move(name), face_a, face_b, p0_B, p1_B, p0_B, p1_B, 0};
}

Portal opening(std::string name, int face_a, const Eigen::Vector3d& a0_B, const Eigen::Vector3d& a1_B, int face_b,
               const Eigen::Vector3d& b0_B, const Eigen::Vector3d& b1_B, double extra_length) {
  return {std::move(name), face_a, face_b, a0_B, a1_B, b0_B, b1_B, extra_length};
}

int HarnessGeometry::face_index(const std::string& name) const {
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (faces[i].name == name) return static_cast<int>(i);
  return -1;
}

void validate(const HarnessGeometry& g) {
  Violations v;
  std::set<std::string> names;
  for (std::size_t i = 0; i < g.faces.size(); ++i) {
    const std::string at = fmt::format("faces[{}]", i);
    validate_face(g.faces[i], at, v);
    if (!names.insert(g.faces[i].name).second) v.add(at + ".name", g.faces[i].name, "duplicate face name");
  }
  const int n = static_cast<int>(g.faces.size());
  for (std::size_t i = 0; i < g.portals.size(); ++i) {
    const Portal& p = g.portals[i];
    const std::string at = fmt::format("portals[{}]", i);
    if (p.face_a < 0 || p.face_a >= n || p.face_b < 0 || p.face_b >= n || p.face_a == p.face_b) {
      v.add(at + ".faces", fmt::format("[{}, {}]", p.face_a, p.face_b), fmt::format("must be two faces of [0, {})", n));
      continue;
    }
    v.require_non_negative(at + ".extra_length", p.extra_length, "m");
    check_on_face(g.faces[p.face_a], p.a0_B, at + ".a0", v);
    check_on_face(g.faces[p.face_a], p.a1_B, at + ".a1", v);
    check_on_face(g.faces[p.face_b], p.b0_B, at + ".b0", v);
    check_on_face(g.faces[p.face_b], p.b1_B, at + ".b1", v);
  }
  v.throw_if_any();
}

}  // namespace satlayout::harness
