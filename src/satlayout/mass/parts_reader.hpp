#pragma once
// Reading parts (SPEC §1) from a spec file. The part form is shared by the
// massprops command, layout fixed masses and the design pipeline:
//   {name, shape: box|cylinder|panel|hollow_cylinder|point|given, mass,
//    position: [x, y, z], rotation_deg | rotation: {axis, angle} | {matrix},
//    size: [a, b, h] (box, panel), radius, height (cylinder),
//    radius, inner_radius, height (hollow_cylinder),
//    inertia: 3x3 rows or {xx, yy, zz, xy, yz, xz} (given; positive-sum products)}

#include "satlayout/io/spec_node.hpp"
#include "satlayout/mass/part.hpp"

#include <vector>

namespace satlayout {

// The field definitions (io/spec_fields.hpp): a part, a rotation, a list of
// parts (layout fixed_parts, bus other_masses) and a parts file.
const MapDef& part_fields();
const MapDef& rotation_fields();
const FieldType& parts_list_type();
const MapDef& parts_file_fields();

Part read_part(const SpecNode& node);
// A list of parts; names must be unique.
std::vector<Part> read_parts(const SpecNode& list);
// A whole parts file: a map with the keys `parts` and `description`.
std::vector<Part> read_parts_spec(const SpecNode& root);
std::vector<Part> read_parts_file(const std::string& path);

// Reads a rotation from `rotation_deg` (about Z, degrees when a bare number)
// or `rotation` ({axis, angle} or {matrix}) in a map; identity when neither.
Eigen::Matrix3d read_rotation(const SpecNode& map);

}  // namespace satlayout
