#include "satlayout/design/input_kinds.hpp"

#include "satlayout/attitude/maneuver_reader.hpp"
#include "satlayout/bus/bus_spec_reader.hpp"
#include "satlayout/design/mission.hpp"
#include "satlayout/harness/harness_reader.hpp"
#include "satlayout/io/spec_schema.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"
#include "satlayout/mass/parts_reader.hpp"
#include "satlayout/propulsion/mission_profile_reader.hpp"
#include "satlayout/thermal/thermal_spec_reader.hpp"
#include "satlayout/thruster_design/design_reader.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <array>

namespace satlayout::design {
namespace {

const std::array kKinds{
    InputKind{"parts", "satlayout parts file", "massprops", parts_file_fields},
    InputKind{"thrusters", "satlayout thruster configuration",
              "thrusters analyze, allocate, simulate, compare; thruster design `initial`, `reference`",
              thrusters::thruster_file_fields},
    InputKind{"thruster-design", "satlayout thruster design file", "thrusters optimize, study, compare --demands",
              thruster_design::design_file_fields},
    InputKind{"maneuver", "satlayout manoeuvre", "thrusters simulate", attitude::maneuver_file_fields},
    InputKind{"layout", "satlayout layout input", "layout optimize", layout::layout_file_fields},
    InputKind{"layout-result", "satlayout layout result (what layout check reads)", "layout check",
              layout::layout_result_fields},
    InputKind{"bus-design", "satlayout bus design file", "layout design; the mission's `bus`", bus::bus_file_fields},
    InputKind{"mission", "satlayout mission file", "design", mission_file_fields},
    InputKind{"mission-profile", "satlayout propulsion mission profile", "the lifetime propellant budget",
              propulsion::mission_profile_fields},
    InputKind{"thermal", "satlayout thermal model", "no command yet (the bus design's thermal block, alone)",
              thermal::thermal_file_fields},
    InputKind{"harness", "satlayout harness connection list", "no command yet (the bus design's harness block, alone)",
              harness::harness_fields},
};

}  // namespace

std::span<const InputKind> input_kinds() { return kKinds; }

const InputKind* find_input_kind(std::string_view name) {
  for (const auto& k : kKinds)
    if (k.name == name) return &k;
  return nullptr;
}

std::string input_kind_schema(const InputKind& kind) { return json_schema_text(kind.fields(), kind.title); }

}  // namespace satlayout::design
