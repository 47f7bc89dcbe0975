// The heat and harness terms the layout optimiser will evaluate (docs/thermal.md,
// docs/harness.md): the smooth flux-density penalty with its gradient and
// the harness mass with its gradient, 40 units; and the checks a verifier
// runs once: the exact flux maximum, every connection's shortest route and
// the thermal network of the units. `bench_thermal_harness --table` prints
// the solar and radiator figures docs/thermal.md quotes.
#include <benchmark/benchmark.h>

#include "satlayout/core/rng.hpp"
#include "satlayout/harness/harness.hpp"
#include "satlayout/thermal/smooth_flux.hpp"
#include "satlayout/thermal/thermal_check.hpp"

#include <fmt/format.h>

#include <cstring>
#include <numbers>

namespace {

using namespace satlayout;
using V = Eigen::Vector3d;

// 20 units on one radiator panel of 2.0 m x 3.0 m (a GEO north or south panel).
std::vector<thermal::FluxSource> panel_units(Rng& rng, bool turned) {
  std::vector<thermal::FluxSource> s;
  for (int i = 0; i < 20; ++i)
    s.push_back({{uniform(rng, -0.8, 0.8), uniform(rng, -1.3, 1.3)},
                 {uniform(rng, 0.15, 0.4), uniform(rng, 0.15, 0.4)},
                 turned ? uniform(rng, 0, 2 * std::numbers::pi) : std::numbers::pi / 2 * (i % 2),
                 uniform(rng, 10, 150)});
  return s;
}

const thermal::FluxPanel kPanel{{2.0, 3.0}, 0.1};

// Range 0: grid step [mm] (the edge width is twice it); range 1: 1 = free rotations.
void BM_SmoothFluxPenalty40(benchmark::State& state) {
  Rng rng(3);
  const double step = state.range(0) * 1e-3;
  const bool turned = state.range(1) == 1;
  const auto north = panel_units(rng, turned), south = panel_units(rng, turned);
  thermal::SmoothFluxTerm a(kPanel, 1500, {2 * step, step}), b(kPanel, 1500, {2 * step, step});
  std::vector<Eigen::Vector3d> ga, gb;
  for (auto _ : state) {
    benchmark::DoNotOptimize(a.evaluate(north, &ga) + b.evaluate(south, &gb));
    benchmark::ClobberMemory();
  }
  state.counters["samples_per_panel"] = static_cast<double>(a.field().size());
}
BENCHMARK(BM_SmoothFluxPenalty40)->Args({20, 0})->Args({20, 1})->Args({40, 0})->Args({40, 1})
    ->Unit(benchmark::kMicrosecond);

void BM_ExactFluxMaximum20(benchmark::State& state) {
  Rng rng(3);
  const auto units = panel_units(rng, state.range(0) == 1);
  for (auto _ : state) benchmark::DoNotOptimize(thermal::max_flux_density(kPanel, units));
}
BENCHMARK(BM_ExactFluxMaximum20)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// A bus of 2.0 m x 2.2 m x 3.0 m: four walls, two floors (z = 0.5, 2.0),
// the edges they share, the corners, and the central cylinder from floor
// to floor; 10 units on each of the north and south walls and the floors.
harness::HarnessGeometry bus_geometry() {
  harness::HarnessGeometry g;
  g.faces = {{"north", V(0, -1.1, 1.5), V::UnitX(), V::UnitZ(), {2.0, 3.0}},
             {"south", V(0, 1.1, 1.5), -V::UnitX(), V::UnitZ(), {2.0, 3.0}},
             {"east", V(1, 0, 1.5), V::UnitY(), V::UnitZ(), {2.2, 3.0}},
             {"west", V(-1, 0, 1.5), -V::UnitY(), V::UnitZ(), {2.2, 3.0}},
             {"floor1", V(0, 0, 0.5), V::UnitX(), V::UnitY(), {2.0, 2.2}},
             {"floor2", V(0, 0, 2.0), V::UnitX(), V::UnitY(), {2.0, 2.2}}};
  for (const int f : {4, 5}) {
    const double z = g.faces[f].center_B.z();
    g.portals.push_back(harness::shared_edge("n", 0, f, V(-1, -1.1, z), V(1, -1.1, z)));
    g.portals.push_back(harness::shared_edge("s", 1, f, V(-1, 1.1, z), V(1, 1.1, z)));
    g.portals.push_back(harness::shared_edge("e", 2, f, V(1, -1.1, z), V(1, 1.1, z)));
    g.portals.push_back(harness::shared_edge("w", 3, f, V(-1, -1.1, z), V(-1, 1.1, z)));
  }
  for (const auto& [a, b, x, y] : {std::tuple{0, 2, 1.0, -1.1}, {0, 3, -1.0, -1.1}, {1, 2, 1.0, 1.1}, {1, 3, -1.0, 1.1}})
    g.portals.push_back(harness::shared_edge("corner", a, b, V(x, y, 0), V(x, y, 3)));
  g.portals.push_back(harness::opening("cylinder", 4, V(0, 0, 0.5), V(0, 0, 0.5), 5, V(0, 0, 2), V(0, 0, 2), 0.05));
  return g;
}

struct BusHarness {
  harness::HarnessGeometry geometry = bus_geometry();
  std::vector<harness::ConnectorPoint> connectors;
  harness::HarnessSpec spec;
  std::vector<std::pair<int, int>> ends;
};

BusHarness bus_harness() {
  BusHarness h;
  Rng rng(5);
  for (int face : {0, 1, 4, 5})
    for (int i = 0; i < 10; ++i) {
      const auto& f = h.geometry.faces[face];
      const Eigen::Vector2d uv(uniform(rng, -0.45, 0.45) * f.size.x(), uniform(rng, -0.45, 0.45) * f.size.y());
      const V inward = face < 4 ? V(-f.center_B.x(), -f.center_B.y(), 0).normalized() : V::UnitZ();
      h.connectors.push_back({face, f.point(uv) + uniform(rng, 0.05, 0.15) * inward});
    }
  h.spec.routing_factor = 1.3;
  for (int c = 0; c < 60; ++c) {
    const int a = static_cast<int>(uniform(rng, 0, 40)) % 40;
    const int b = (a + 1 + static_cast<int>(uniform(rng, 0, 39))) % 40;
    h.ends.emplace_back(a, b);
    h.spec.connections.push_back({"u" + std::to_string(a), "u" + std::to_string(b),
                                  c % 3 ? harness::ConnectionType::data : harness::ConnectionType::power, 0.05});
  }
  return h;
}

// Range 0: smoothing [mm] (0: the exact length and its a.e. gradient).
void BM_HarnessMass40(benchmark::State& state) {
  const BusHarness h = bus_harness();
  harness::HarnessMassTerm term(h.spec, h.geometry, h.ends);
  term.plan(h.connectors);
  std::vector<Eigen::Vector3d> grad;
  const double smoothing = state.range(0) * 1e-3;
  for (auto _ : state) benchmark::DoNotOptimize(term.evaluate(h.connectors, &grad, smoothing));
  state.counters["connections"] = static_cast<double>(h.ends.size());
}
BENCHMARK(BM_HarnessMass40)->Arg(0)->Arg(10)->Unit(benchmark::kMicrosecond);

void BM_HarnessPlan40(benchmark::State& state) {
  const BusHarness h = bus_harness();
  harness::HarnessMassTerm term(h.spec, h.geometry, h.ends);
  for (auto _ : state) term.plan(h.connectors);
}
BENCHMARK(BM_HarnessPlan40)->Unit(benchmark::kMillisecond);

// 40 units on two heat-pipe radiators and two floors, cavity, two cases.
void BM_ThermalCheck40(benchmark::State& state) {
  Rng rng(9);
  thermal::ThermalSpec s;
  for (const auto& [name, face] : {std::pair{"north", thermal::BodyFace::north}, {"south", thermal::BodyFace::south}}) {
    thermal::Radiator r;
    r.name = name;
    r.face = face;
    r.size = {2.0, 3.0};
    r.area = 6.0;
    r.max_temperature = 318.15;
    r.spreading_radius = 0.1;
    s.radiators.push_back(r);
  }
  s.plates = {{"floor1", 4.4, 0.85}, {"floor2", 4.4, 0.85}};
  for (const char* p : {"floor1", "floor2"})
    for (const char* r : {"north", "south"}) s.joints.push_back({p, r, 2.0});
  const char* mounts[] = {"north", "south", "floor1", "floor2"};
  for (int i = 0; i < 40; ++i) {
    thermal::ThermalUnit u;
    u.name = "u" + std::to_string(i);
    u.mount = mounts[i / 10];
    u.thermal.dissipation = {{"nominal", uniform(rng, 5, 60)}, {"safe", uniform(rng, 0, 10)}};
    u.thermal.operating = {253, 333};
    u.thermal.interface_conductance = uniform(rng, 1, 8);
    u.thermal.emissivity = 0.85;
    u.thermal.radiating_area = 0.1;
    s.units.push_back(u);
  }
  for (auto _ : state) benchmark::DoNotOptimize(thermal::check_thermal(s));
}
BENCHMARK(BM_ThermalCheck40)->Unit(benchmark::kMillisecond);

// The worst solar input of every face (peak and daily average, defaults) and
// the capacity of the example north panel (2.8 m^2, ε 0.80, α_EOL 0.22, 45 °C).
void print_table() {
  thermal::SolarEnvironment peak, average;
  average.model = thermal::SolarInputModel::orbit_average;
  fmt::print("| face | worst peak [W/m^2] | day (from J2000.0) | declination [deg] | worst daily average [W/m^2] | "
             "view factor to the Earth |\n|---|---|---|---|---|---|\n");
  for (const auto& [face, name] : thermal::kBodyFaceNames.names) {
    const auto p = thermal::worst_solar_input(face, peak), a = thermal::worst_solar_input(face, average);
    fmt::print("| {} | {:.1f} | {:.2f} | {:.2f} | {:.1f} | {:.3e} |\n", name, p.flux, p.day, p.declination * 180 / std::numbers::pi,
               a.flux, thermal::earth_view_factor(face, peak));
  }
  thermal::Radiator north;
  north.name = "north";
  north.size = {2.0, 1.5};
  north.area = 2.8;
  north.surface = {0.80, 0.08, 0.22};
  north.max_temperature = 318.15;
  const auto c = thermal::worst_case_capacity(north, peak, 3);
  fmt::print("\nnorth panel 2.8 m^2, 45 degC, EOL, 3 K sink: emitted {:.1f} W, Sun absorbed {:.1f} W, Earth {:.2f} W "
             "(infrared {:.3f} W/m^2, albedo {:.3f} W/m^2 incident), capacity {:.1f} W ({:.1f} W/m^2)\n",
             c.emitted, c.absorbed, c.absorbed_earth, c.external.earth_infrared, c.external.albedo, c.capacity, c.areal);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "--table") == 0) {
    print_table();
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
