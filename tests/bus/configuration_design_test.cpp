// Configuration design of study L's satellite (examples/layout/geo-comsat.yaml)
// and the errors a bad specification gets; the detail-layout spec of all
// floors and the two conditions built from it.
#include "satlayout/bus/bus_conditions.hpp"
#include "satlayout/bus/bus_layout.hpp"
#include "satlayout/bus/bus_spec_reader.hpp"
#include "satlayout/bus/configuration_design.hpp"
#include "satlayout/layout/layout_verifier.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

using namespace satlayout;
using namespace satlayout::bus;

namespace {

std::string example_text() {
  std::ifstream in(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/layout/geo-comsat.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

BusSpec example() { return read_bus_spec(load_spec_text(example_text(), "geo-comsat.yaml")); }

// The example with one piece of text replaced (it must occur).
std::string edited(const std::string& from, const std::string& to) {
  std::string t = example_text();
  const auto at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) t.replace(at, from.size(), to);
  return t;
}

std::string design_error(const std::string& text) {
  try {
    design_configuration(read_bus_spec(load_spec_text(text, "bad.yaml")));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ConfigurationDesign, StudyLsBusFromItsLauncherAndTanks) {
  const BusSpec spec = example();
  const BusConfiguration c = design_configuration(spec);
  EXPECT_NEAR(c.square_side, 2.143, 1e-3);
  EXPECT_NEAR(c.size.x(), 1.7, 1e-3);
  EXPECT_NEAR(c.size.y(), 1.4, 1e-3);
  EXPECT_NEAR(c.size.z(), 2.8, 1e-9);
  ASSERT_EQ(c.floors.size(), 3u);
  EXPECT_NEAR(c.floors[1].plate_z, 0.9, 1e-9);
  EXPECT_NEAR(c.floors[2].plate_z, 2.3, 1e-9);
  EXPECT_EQ(c.floors[0].governed_by, "PRP1");  // the spacing above each floor
  EXPECT_EQ(c.floors[1].governed_by, "PLT");
  EXPECT_EQ(c.floors[2].governed_by, "TCRR");
  // Capsule volume = the tank volume.
  for (const auto& t : c.tanks) {
    const double r = t.tank.radius, L = t.length;
    EXPECT_NEAR(std::numbers::pi * r * r * (L - 2 * r) + 4.0 / 3 * std::numbers::pi * r * r * r, t.tank.volume, 1e-12);
  }
  EXPECT_LE(c.stack_height, c.size.z() - spec.structure.plate_thickness);
  // Budget: every mass counted once; wet = dry + propellant = the launch parts' total.
  EXPECT_NEAR(c.budget.propellant, 970 + 525, 1e-9);
  EXPECT_NEAR(c.budget.wet, c.budget.dry + c.budget.propellant, 1e-9);
  double launch = 0;
  for (const auto& p : launch_fixed_parts(spec, c)) launch += p.mass;
  for (const auto& e : spec.equipment)
    if (e.mount == Mount::floor) launch += e.mass;
  EXPECT_NEAR(launch, c.budget.wet, 1e-9);
  EXPECT_GT(c.budget.margin, spec.launcher.mass_margin);
  // Every derived number names its rule.
  for (const auto& n : c.numbers) EXPECT_FALSE(n.rule.empty()) << n.name;
}

TEST(ConfigurationDesign, UnitTallerThanEveryFloorSpacing) {
  const std::string e = design_error(edited("size: [230 mm, 179 mm, 149 mm]", "size: [230 mm, 179 mm, 1500 mm]"));
  EXPECT_NE(e.find("taller than every floor spacing"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.yaml:"), std::string::npos) << e;
}

TEST(ConfigurationDesign, TanksThatDoNotFitTheFairing) {
  const std::string wide = design_error(edited("shell_mass: 30 kg, radius: 490 mm", "shell_mass: 30 kg, radius: 700 mm"));
  EXPECT_NE(wide.find("tanks do not fit the fairing"), std::string::npos) << wide;
  // Long, thin tanks: the stack outgrows the fairing's cylindrical section.
  std::string t = edited("shell_mass: 30 kg, radius: 490 mm", "shell_mass: 30 kg, radius: 250 mm");
  const auto at = t.find("shell_mass: 25 kg, radius: 490 mm");
  t.replace(at, std::string("shell_mass: 25 kg, radius: 490 mm").size(), "shell_mass: 25 kg, radius: 250 mm");
  const std::string tall = design_error(t);
  EXPECT_NE(tall.find("tanks do not fit the fairing"), std::string::npos) << tall;
}

TEST(ConfigurationDesign, MassOverTheLaunchersCapacity) {
  const std::string e = design_error(edited("capacity: 2600 kg", "capacity: 2200 kg"));
  EXPECT_NE(e.find("mass over the launcher's capacity"), std::string::npos) << e;
  EXPECT_NE(e.find("launcher.capacity"), std::string::npos) << e;
}

TEST(ConfigurationDesign, UnknownKeysAndBadPinsAreInputErrors) {
  EXPECT_THROW(read_bus_spec(load_spec_text(edited("floors: 3 ", "floors: 3\n  colour: red "), "x.yaml")), InputError);
  EXPECT_THROW(read_bus_spec(load_spec_text(edited("{subsystem: ttc, floor: 3}", "{subsystem: ttc, floor: 4}"), "x.yaml")),
               InputError);
}

TEST(ConfigurationDesign, ABusSpecNamesEveryRuleItBreaksAtOnce) {
  BusSpec spec = example();
  spec.launcher.mass_margin = 2;
  spec.primary.retries = 50;
  spec.arrays.mass = -1;
  try {
    validate(spec);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 3u) << e.what();
    EXPECT_EQ(e.issues()[0].where.key, "launcher.mass_margin");
    EXPECT_EQ(e.issues()[1].where.key, "primary_layout.retries");
    EXPECT_EQ(e.issues()[2].where.key, "solar_arrays.mass");
    EXPECT_EQ(e.issues()[2].where.file, "geo-comsat.yaml");
  }
}

TEST(ConfigurationDesign, DetailLayoutEvaluationsAndPatienceAreAutoOrACount) {
  EXPECT_FALSE(example().settings.local_evaluations);  // auto
  const std::string opt = "iterations: 1000, patience: 150}";
  EXPECT_EQ(read_bus_spec(load_spec_text(edited(opt, "iterations: 1000, patience: 150, local_evaluations: 250}"), "x.yaml"))
                .settings.local_evaluations,
            250);
  EXPECT_EQ(read_bus_spec(load_spec_text(edited(opt, "iterations: 1000, patience: 150, local_evaluations: auto}"), "x.yaml"))
                .settings.local_evaluations,
            std::nullopt);
  EXPECT_THROW(
      read_bus_spec(load_spec_text(edited(opt, "iterations: 1000, patience: 150, local_evaluations: 5}"), "x.yaml")),
      InputError);
  // Patience too: the example sets 150; auto is resolved for the layout problem (resolve()).
  EXPECT_EQ(example().settings.patience, 150);
  EXPECT_EQ(read_bus_spec(load_spec_text(edited(opt, "iterations: 1000, patience: auto}"), "x.yaml")).settings.patience,
            std::nullopt);
  EXPECT_THROW(read_bus_spec(load_spec_text(edited(opt, "iterations: 1000, patience: 0}"), "x.yaml")), InputError);
}

// A bus file without `runs` makes one detail-layout run an attempt (its
// runs are never auto: they are counted before the floors are assigned).
TEST(ConfigurationDesign, DetailLayoutRunsAreOneUnlessTheFileSaysOtherwise) {
  const std::string opt = "{seed: 1, runs: 1, circle_accuracy: 5 mm, iterations: 1000, patience: 150}";
  ASSERT_NE(example_text().find(opt), std::string::npos);
  EXPECT_EQ(read_bus_spec(load_spec_text(edited(opt, "{seed: 1, iterations: 1000}"), "x.yaml")).settings.runs, 1);
  EXPECT_EQ(read_bus_spec(load_spec_text(edited(opt, "{seed: 1, runs: 3}"), "x.yaml")).settings.runs, 3);
  EXPECT_EQ(BusSpec{}.settings.runs, 1);
  EXPECT_THROW(read_bus_spec(load_spec_text(edited(opt, "{runs: auto}"), "x.yaml")), InputError);
}

TEST(BusLayout, AllFloorsInOneSpecWithTheCylinderKeptOut) {
  const BusSpec spec = example();
  const BusConfiguration c = design_configuration(spec);
  const auto problem = assignment_problem(spec, c, {0.45, 0.45, 0.45});
  // Launch-condition moment of everything else: the unit heights and the rest add to the total.
  EXPECT_NEAR(problem.total_mass(), c.budget.wet, 1e-9);
  Assignment a;
  for (const auto& u : problem.units) a.floor_of.push_back(u.pinned >= 0 ? u.pinned : 2);
  const layout::LayoutSpec ls = detail_layout_spec(spec, c, a);
  ASSERT_EQ(ls.domains.size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_NEAR(ls.domains[j].z_B, c.floors[j].face_z, 1e-12);
    ASSERT_EQ(ls.domains[j].keep_outs.size(), 1u);
    EXPECT_NEAR(std::get<layout::Circle>(ls.domains[j].keep_outs[0]).radius, c.cylinder_radius, 1e-12);
  }
  EXPECT_EQ(ls.components.size(), problem.units.size());
  EXPECT_EQ(ls.near.size(), spec.near.size());
  EXPECT_EQ(ls.far.size(), spec.far.size());
  EXPECT_EQ(ls.near_wall.size(), spec.near_wall.size());
  for (std::size_t i = 0; i < ls.components.size(); ++i) {
    EXPECT_EQ(ls.components[i].name, problem.units[i].name);
    EXPECT_EQ(static_cast<int>(ls.components[i].domain), a.floor_of[i]);
    // eq. 5: the unit's CoM height is the problem's.
    EXPECT_NEAR(layout::component_z(ls, i), problem.unit_z(i, ls.components[i].domain), 1e-12);
  }

  // Two conditions at any pose: masses, migration, stability terms.
  layout::Pose q(3 * ls.components.size(), 0.0);
  const Conditions k = evaluate_conditions(spec, c, ls, q);
  EXPECT_NEAR(k.launch.mass, c.budget.wet, 1e-9);
  EXPECT_NEAR(k.nominal.mass, c.budget.dry, 1e-9);
  EXPECT_NEAR((k.com_migration_B - (k.nominal.com_B - k.launch.com_B)).norm(), 0, 1e-15);
  const auto I = k.nominal.moments();
  const auto g = layout::stability_terms(layout::StabilityRegion::b, I.x(), I.y(), I.z());
  ASSERT_EQ(k.stability.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(k.stability[i].value, g[i]);
    EXPECT_EQ(k.stability[i].satisfied, g[i] <= 0);
  }
  EXPECT_GT(k.lateral.frequency_hz, 0);
  EXPECT_GT(k.axial.frequency_hz, k.lateral.frequency_hz);
}
