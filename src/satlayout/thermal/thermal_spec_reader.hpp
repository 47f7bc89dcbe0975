#pragma once
// Reads the thermal inputs (docs/thermal.md, "Input"): the field
// definitions of a unit's thermal keys (dissipation per mode, operating
// temperatures, interface conductance, radiation to the cavity), of the
// thermal block (radiators, plates, joints, cavity, space temperature, Sun,
// load cases) and of the standalone `thermal` kind (the block plus its
// units). The bus design file includes the unit keys in its equipment
// entries and the block as its `thermal` key; the readers read them from
// any map that declares them. Every rule broken is an InputError at
// file:line:column.

#include "satlayout/io/spec_node.hpp"
#include "satlayout/thermal/thermal_model.hpp"

#include <string>
#include <vector>

namespace satlayout::thermal {

// dissipation, operating_temperature, interface_conductance, emissivity, radiating_area.
std::vector<Field> unit_thermal_fields();
// The thermal block: radiators, plates, joints, cavity, space_temperature, sun, cases.
const MapDef& thermal_block_fields();
// The `thermal` kind: the block's keys and `units` (name, mount, position,
// footprint, rotation_deg and the unit keys).
const MapDef& thermal_file_fields();

// A unit's thermal keys, from a map that declares unit_thermal_fields().
UnitThermal read_unit_thermal(const SpecNode& unit);
// The block's keys into `out` (its units untouched), from a map that declares them.
void read_thermal_block(const SpecNode& block, ThermalSpec& out);

ThermalSpec read_thermal(const SpecNode& root);
ThermalSpec read_thermal_file(const std::string& path);

}  // namespace satlayout::thermal
