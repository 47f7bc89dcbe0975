#include "satlayout/design/stage_cache.hpp"

#include "satlayout/core/content_hash.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

namespace satlayout::design {

std::string stage_key(const std::string& stage, const std::vector<std::string>& inputs, std::uint64_t seed,
                      const std::string& tool_version, const std::vector<std::string>& upstream_keys) {
  ContentHash h;
  h.field(stage).field(fmt::format("seed {}", seed)).field(tool_version);
  h.field(fmt::format("{} inputs", inputs.size()));
  for (const auto& in : inputs) h.field(in);
  h.field(fmt::format("{} upstream", upstream_keys.size()));
  for (const auto& k : upstream_keys) h.field(k);
  return h.hex();
}

std::optional<nlohmann::json> reusable_stage(const std::filesystem::path& dir, const std::string& key,
                                             std::string* why) {
  const auto miss = [&](const std::string& reason) -> std::optional<nlohmann::json> {
    if (why) *why = reason;
    return std::nullopt;
  };
  std::ifstream in(dir / "stage.json");
  if (!in) return miss("");
  std::ostringstream text;
  text << in.rdbuf();
  // A damaged record only means the stage runs again.
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return miss("stage.json is not a JSON object");
  if (!j.contains("key") || !j["key"].is_string() || j["key"].get<std::string>() != key) return miss("");
  if (!j.contains("files") || !j["files"].is_array() || !j.contains("data"))
    return miss("stage.json lacks its files or data");
  for (const auto& f : j["files"])
    if (!f.is_string() || !std::filesystem::is_regular_file(dir / f.get<std::string>()))
      return miss(fmt::format("a file stage.json lists is missing ({})", f.dump()));
  return j["data"];
}

std::string stage_record_text(const std::string& stage, const std::string& key, const std::vector<std::string>& files,
                              const std::vector<std::string>& inputs, const nlohmann::json& data) {
  const nlohmann::json j{{"stage", stage}, {"key", key}, {"files", files}, {"inputs", inputs}, {"data", data}};
  return j.dump(2) + "\n";
}

}  // namespace satlayout::design
