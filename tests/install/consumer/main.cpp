// A user's program against the installed satlayout: mass properties of a
// parts file and the capability of a thruster file, printed as key value
// lines for tests/install/install_and_build_consumer.cmake to compare with
// the installed CLI's JSON.
#include <satlayout/core/error.hpp>
#include <satlayout/mass/mass_properties.hpp>
#include <satlayout/mass/parts_reader.hpp>
#include <satlayout/thrusters/thruster_analysis.hpp>
#include <satlayout/thrusters/thruster_reader.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer PARTS.yaml THRUSTERS.yaml\n");
    return 2;
  }
  try {
    const auto parts = satlayout::read_parts_file(argv[1]);
    const auto mp = satlayout::compute_mass_properties(parts);
    std::printf("mass %.17g\n", mp.mass);
    std::printf("com_z %.17g\n", mp.com_B.z());
    std::printf("izz %.17g\n", mp.inertia_C(2, 2));
    const auto config = satlayout::thrusters::read_thruster_config_file(argv[2]);
    const auto analyses = satlayout::thrusters::analyze(config);
    std::printf("positive_spanning %d\n", analyses.front().capability.positive_spanning ? 1 : 0);
    std::printf("capability_radius %.17g\n", analyses.front().capability.capability_radius);
  } catch (const satlayout::InputError& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
  return 0;
}
