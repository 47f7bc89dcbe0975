#pragma once
// The design pipeline's stage cache (docs/design-pipeline.md): each stage
// writes its outputs into OUT/stages/<stage>/ and, last, a stage.json with
// its key and the data later stages need. A stage is reused when its key
// (stage name + the content of its generated input + seed + tool version +
// the keys of the stages it reads) equals the stored one and every file it
// listed is still there. Later stages read stage.json whether the stage ran
// or was reused, so both feed them the same data.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace satlayout::design {

std::string stage_key(const std::string& stage, const std::vector<std::string>& inputs, std::uint64_t seed,
                      const std::string& tool_version, const std::vector<std::string>& upstream_keys);

// The stored data of the stage in `dir` if its key is `key` and its files
// exist. Otherwise nullopt; `why` (when given) is left empty for a plain miss
// (no record, another key) and says what is wrong with a record that holds
// this key but cannot be used (not JSON, a listed file missing): the stage
// then runs again.
std::optional<nlohmann::json> reusable_stage(const std::filesystem::path& dir, const std::string& key,
                                             std::string* why = nullptr);

// The text of stage.json: the main file of the stage folder's output set,
// renamed after the outputs. `files`: every file of the stage, relative to
// the folder; `inputs`: those of them the stage's command reads.
std::string stage_record_text(const std::string& stage, const std::string& key, const std::vector<std::string>& files,
                              const std::vector<std::string>& inputs, const nlohmann::json& data);

}  // namespace satlayout::design
