#pragma once
// The design pipeline's one self-contained HTML report, drawn from
// design.json and the SVG figures the stages wrote into OUT/stages/ (a
// writer: it never recomputes a result).

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace satlayout::design {

// reused[k]: whether stage k of design["stages"] was reused from the cache.
std::string design_report_html(const nlohmann::json& design, const std::vector<bool>& reused,
                               const std::filesystem::path& out_dir);

}  // namespace satlayout::design
