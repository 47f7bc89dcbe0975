#include "satlayout/design/stage_cache.hpp"

#include "satlayout/core/content_hash.hpp"
#include "satlayout/io/atomic_file.hpp"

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

std::optional<nlohmann::json> reusable_stage(const std::filesystem::path& dir, const std::string& key) {
  std::ifstream in(dir / "stage.json");
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  // A damaged record only means the stage runs again.
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("key", std::string()) != key || !j.contains("files") ||
      !j.contains("data"))
    return std::nullopt;
  for (const auto& f : j["files"])
    if (!f.is_string() || !std::filesystem::is_regular_file(dir / f.get<std::string>())) return std::nullopt;
  return j["data"];
}

std::string stage_record_text(const std::string& stage, const std::string& key, const std::vector<std::string>& files,
                              const nlohmann::json& data) {
  const nlohmann::json j{{"stage", stage}, {"key", key}, {"files", files}, {"data", data}};
  return j.dump(2) + "\n";
}

void record_stage(const std::filesystem::path& dir, const std::string& stage, const std::string& key,
                  const std::vector<std::string>& files, const nlohmann::json& data) {
  write_file_atomically((dir / "stage.json").string(), stage_record_text(stage, key, files, data));
}

}  // namespace satlayout::design
