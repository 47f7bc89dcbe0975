#include "satlayout/attitude/monte_carlo.hpp"

#include "satlayout/core/rng.hpp"
#include "satlayout/core/rotation.hpp"

#include <fmt/format.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <numbers>

namespace satlayout::attitude {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Standard normal by Box–Muller from the platform-exact uniform01.
double normal(Rng& rng) {
  const double u1 = 1.0 - uniform01(rng);  // in (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

// Two unit vectors normal to d.
std::pair<Eigen::Vector3d, Eigen::Vector3d> normals_of(const Eigen::Vector3d& d) {
  const Eigen::Vector3d helper = std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = d.cross(helper).normalized();
  return {u, d.cross(u)};
}

bool physical(const Eigen::Matrix3d& I) {
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  return m[0] > 0 && m[0] + m[1] >= m[2];
}

}  // namespace

std::uint64_t case_seed(std::uint64_t seed, int index) {
  return splitmix64(splitmix64(seed) ^ static_cast<std::uint64_t>(index));
}

Plant dispersed_plant(const thrusters::ThrusterConfig& config, const Plant& nominal, const MonteCarloSigmas& s,
                      std::uint64_t seed, MonteCarloCase& drawn) {
  Rng rng(seed);
  Plant p = nominal;
  // Redraw (from the same engine) the rare inertia that is no longer physical.
  for (int attempt = 0; attempt < 100; ++attempt) {
    for (int k = 0; k < 3; ++k) drawn.inertia_scale[k] = 1 + s.inertia * normal(rng);
    Eigen::Matrix3d I = nominal.inertia_C;
    const Eigen::Vector3d sc = drawn.inertia_scale.cwiseSqrt();
    I = sc.asDiagonal() * I * sc.asDiagonal();  // scales the diagonal by the factors, keeps the tensor symmetric
    if (drawn.inertia_scale.minCoeff() > 0 && physical(I)) {
      p.inertia_C = I;
      break;
    }
  }
  for (int k = 0; k < 3; ++k) drawn.com_offset_B[k] = s.com * normal(rng);
  p.com_B = nominal.com_B + drawn.com_offset_B;
  drawn.max_misalignment = 0;
  for (std::size_t i = 0; i < config.thrusters.size(); ++i) {
    const auto [u, v] = normals_of(p.thrust_dir_B[i]);
    const Eigen::Vector3d tilt = s.misalignment * (normal(rng) * u + normal(rng) * v);
    drawn.max_misalignment = std::max(drawn.max_misalignment, tilt.norm());
    p.thrust_dir_B[i] = rotate_by_rotation_vector(p.thrust_dir_B[i], tilt);
    p.thrust[i] = std::max(0.0, p.thrust[i] * (1 + s.thrust * normal(rng)));
  }
  return p;
}

Distribution distribution_of(std::vector<double> v) {
  Distribution d;
  d.count = static_cast<int>(v.size());
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  d.mean = sum / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - d.mean) * (x - d.mean);
  d.std_dev = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  const auto rank = [&](double q) {
    const auto r = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::clamp<std::size_t>(r, 1, v.size()) - 1];
  };
  d.min = v.front();
  d.p50 = rank(0.5);
  d.p99 = rank(0.99);
  d.max = v.back();
  return d;
}

void check_monte_carlo_work(const thrusters::ThrusterConfig& config, const Maneuver& maneuver, int cases) {
  maneuver.validate(config);  // bounds the periods of one run first
  const double period = maneuver.control_period(config);
  const double work = static_cast<double>(cases) * static_cast<double>(maneuver.control_periods(period));
  if (!(work <= kMaxMonteCarloPeriods))
    maneuver.fail("sequence", fmt::format("{} cases", cases),
                  fmt::format("{} Monte Carlo cases of {} control periods of {:g} s take {:.4g} periods, more than "
                              "the {:g} a Monte Carlo run may take (fewer cases or a shorter sequence)",
                              cases, maneuver.control_periods(period), period, work, kMaxMonteCarloPeriods));
}

MonteCarloResult run_monte_carlo(const thrusters::ThrusterConfig& config, const Maneuver& maneuver,
                                 const MonteCarloOptions& options) {
  if (options.cases < 1) throw std::invalid_argument("monte carlo: at least one case");
  check_monte_carlo_work(config, maneuver, options.cases);
  const Plant nominal = nominal_plant(config, maneuver);
  MonteCarloResult r;
  r.seed = options.seed;
  r.requested = options.cases;
  r.sigmas = maneuver.monte_carlo;
  std::vector<MonteCarloCase> cases(static_cast<std::size_t>(options.cases));
  std::vector<char> done(cases.size(), 0);
  std::atomic<bool> stop{false};
  std::mutex progress_lock;
  int finished = 0;

  SimulationOptions sim_options;
  sim_options.record_timeseries = false;
  const auto run_case = [&](int k) {
    if (stop.load() || (options.should_stop && options.should_stop())) {
      stop = true;
      return;
    }
    MonteCarloCase& c = cases[static_cast<std::size_t>(k)];
    c.index = k;
    c.seed = case_seed(options.seed, k);
    const Plant plant = dispersed_plant(config, nominal, maneuver.monte_carlo, c.seed, c);
    const SimulationResult s = simulate(config, maneuver, plant, sim_options);
    c.fuel = s.fuel;
    c.total_on_time = s.total_on_time;
    c.pulses = s.pulses;
    c.settled = s.settling_time.has_value();
    c.diverged = s.diverged;
    c.settling_time = s.settling_time;
    c.max_error = s.max_error_after_settling;
    c.rms_error = s.rms_error_after_settling;
    c.final_error = s.final_error;
    c.max_error_run = s.max_error;
    done[static_cast<std::size_t>(k)] = 1;
    if (options.on_progress) {
      const std::lock_guard<std::mutex> lock(progress_lock);
      options.on_progress(++finished);
    }
  };
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    // Grain 1: every case is a whole simulation.
    tbb::parallel_for(tbb::blocked_range<int>(0, options.cases, 1), [&](const tbb::blocked_range<int>& range) {
      for (int k = range.begin(); k != range.end(); ++k) run_case(k);
    });
  });

  r.stopped = stop.load();
  std::vector<double> fuel, on, pulses, mx, rms, settle, fin, run_max;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (!done[k]) continue;
    const auto& c = cases[k];
    r.cases.push_back(c);
    fuel.push_back(c.fuel);
    on.push_back(c.total_on_time);
    pulses.push_back(static_cast<double>(c.pulses));
    fin.push_back(c.final_error);
    run_max.push_back(c.max_error_run);
    if (c.settled) {
      mx.push_back(*c.max_error);
      rms.push_back(*c.rms_error);
      settle.push_back(*c.settling_time);
    } else {
      ++r.unsettled;
    }
    if (c.diverged) ++r.diverged;
  }
  r.fuel = distribution_of(fuel);
  r.total_on_time = distribution_of(on);
  r.pulses = distribution_of(pulses);
  r.max_error = distribution_of(mx);
  r.rms_error = distribution_of(rms);
  r.settling_time = distribution_of(settle);
  r.final_error = distribution_of(fin);
  r.max_error_run = distribution_of(run_max);
  return r;
}

}  // namespace satlayout::attitude
