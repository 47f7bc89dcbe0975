// satlayout command-line program: parse -> validate -> run -> write.
// The only translation unit that includes CLI11 (its headers are slow).

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "massprops_command.hpp"
#include "satlayout/core/error.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

}  // namespace

int main(int argc, char** argv) {
  using namespace satlayout;
  CLI::App app{"satlayout: configuration design of a geostationary communication satellite\n"
               "(thruster configuration and component layout)",
               "satlayout"};
  app.set_version_flag("--version", std::string("satlayout ") + SATLAYOUT_VERSION);
  app.require_subcommand(1);
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "No progress output");

  cli::MasspropsOptions massprops;
  auto* massprops_cmd = app.add_subcommand("massprops", "Mass, CoM, inertia, principal axes of a parts file");
  massprops_cmd->add_option("PARTS", massprops.parts_file, "Parts file (YAML)")->required();
  massprops_cmd->add_option("-o,--out", massprops.out, "Output file (default: stdout), written atomically");
  massprops_cmd->add_option("--format", massprops.format, "Output format")
      ->check(CLI::IsMember({"json", "table"}));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }

  try {
    if (*massprops_cmd) return cli::run_massprops(massprops);
    return kExitBadInput;
  } catch (const InputError& e) {
    fmt::print(stderr, "satlayout: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const UsageError& e) {
    fmt::print(stderr, "satlayout: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "satlayout: failed: {}\n", e.what());
    return kExitFailure;
  } catch (...) {
    fmt::print(stderr, "satlayout: failed: unknown error\n");
    return kExitFailure;
  }
}
