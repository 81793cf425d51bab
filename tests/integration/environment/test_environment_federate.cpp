// Integration test of the environment federate `skyfed-environment` (issue 5 item 5;
// docs/environment.md "The federate") with a stand-in vehicle (testfed "vehicle_stub") on a
// straight climbing path: air properties at the recorded altitudes, the thesis square gust in
// its window, turbulence intensity, determinism (processes twice, in-process), validation.
// DDS domains 120-124.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "../harness.h"

using namespace skyfed::testing;
using namespace std::chrono_literals;

namespace {

constexpr long long kStepNs = 10'000'000;     // 10 ms
constexpr long long kDurationNs = 15'200'000'000;  // 15.2 s: the gust at 15 s fits
constexpr long long kSteps = kDurationNs / kStepNs;
constexpr double kGroundMslM = 500.0;
constexpr double kInitialZ1 = -100.0;           // vehicles.sprite-1.initial.position_ned_m
constexpr long long kFirstStateStepNs = 500'000'000;  // the stub publishes from t = 0.5 s on
constexpr double kSigmaMps[3] = {1.0, 1.0, 0.5};

std::string scenario(int domain, const std::string& environment_extra = "",
                     const std::string& vehicles = "") {
  return "name: envfed\n"
         "seed: 11\n"
         "federation:\n"
         "  domain: " + std::to_string(domain) + "\n"
         "  step: 10ms\n"
         "  duration: 15200ms\n"
         "  pacing: afap\n"
         "  join_timeout: 30s\n"
         "federates:\n"
         "  environment: {period: 1}\n"
         "  vehicle_stub/sprite-1: {period: 1}\n"
         "  recorder: {period: 1}\n" +
         (vehicles.empty() ? "vehicles:\n"
                             "  sprite-1: {initial: {position_ned_m: [0, 0, -100]}}\n"
                             "  sprite-2: {}\n"
                           : vehicles) +
         "environment:\n"
         "  ground_altitude_msl_m: 500\n"
         "  wind: {steady_ned_mps: [0, 3, 0]}\n"
         "  gusts: [{at: 15s, shape: square, duration: 100ms, velocity_ned_mps: [10, 0, 0]}]\n"
         "  turbulence: {model: dryden, sigma_mps: [1.0, 1.0, 0.5], scale_length_m: [20, 20, 10],\n"
         "               span_m: 2}\n" +
         environment_extra +
         "testing:\n"
         "  vehicle_stub/sprite-1: {start_position_ned_m: [0, 0, -1000],\n"
         "                          velocity_ned_mps: [20, 0, -100], first_at: 500ms}\n";
}

// US76 below 11 km, written out independently of the model (US76 eq. 18, 33a, 42):
// T = T0 + L H, p = p0 (T0/T)^(g0/(R L)), rho = p/(R T), R = R*/M0.
struct Air {
  double t_k, p_pa, rho_kgpm3;
};
Air us76_troposphere(double z_msl_m) {
  const double r0 = 6356766.0, g0 = 9.80665, r = 8314.32 / 28.9644, lapse = -0.0065;
  const double h = r0 * z_msl_m / (r0 + z_msl_m);
  const double t = 288.15 + lapse * h;
  const double p = 101325.0 * std::pow(288.15 / t, g0 / (r * lapse));
  return {t, p, p / (r * t)};
}

// The three runs every test below looks at: processes twice, then in-process.
struct Runs {
  TempDir dir{"envfed"};
  std::string run[3];
  int status[3] = {-1, -1, -1};
  Runs() {
    const char* flags[3] = {"", "", "--in-process"};
    for (int i = 0; i < 3; ++i) {
      auto s = dir.file("s" + std::to_string(i) + ".yaml", scenario(120 + i));
      run[i] = dir.path() + "/r" + std::to_string(i);
      std::vector<std::string> args{"run", s, "--out", run[i], "--quiet"};
      if (*flags[i]) args.push_back(flags[i]);
      status[i] = run_skyfed(args, dir.path() + "/log" + std::to_string(i));
    }
  }
  std::string db(int i = 0) const { return run[i] + "/run.sqlite"; }
  std::string log(int i) const { return read_text(dir.path() + "/log" + std::to_string(i)); }
};

const Runs& runs() {
  static Runs r;
  return r;
}

struct EnvRow {
  long long valid_ns;
  nlohmann::json j;
};
std::vector<EnvRow> environment_rows(const std::string& db, const std::string& vehicle) {
  std::vector<EnvRow> out;
  for (const auto& row : query(db, "SELECT valid_ns, json FROM samples WHERE topic='EnvironmentSample' "
                                   "AND key='" + vehicle + "' ORDER BY valid_ns")) {
    const auto bar = row.find('|');
    out.push_back({std::stoll(row.substr(0, bar)), nlohmann::json::parse(row.substr(bar + 1))});
  }
  return out;
}

}  // namespace

TEST(EnvironmentFederate, PublishesOneSamplePerListedVehicleEveryStep) {
  const auto& r = runs();
  ASSERT_EQ(r.status[0], 0) << r.log(0);
  auto s = summary(r.run[0]);
  EXPECT_EQ(s["outcome"], "finished");
  const auto stats = s["federates"]["environment"]["stats"];
  // Both listed vehicles, every step, valid at (k+1) dt.
  for (const char* v : {"sprite-1", "sprite-2"}) {
    EXPECT_EQ(stats["vehicles"][v]["samples"], kSteps) << v;
    EXPECT_EQ(query_int(r.db(), std::string("SELECT COUNT(*) FROM samples WHERE topic='EnvironmentSample' "
                                            "AND key='") + v + "'"),
              kSteps);
  }
  EXPECT_EQ(query_int(r.db(), "SELECT MIN(valid_ns) FROM samples WHERE topic='EnvironmentSample'"), kStepNs);
  // Steps 0..50 start before the first state (valid at 0.51 s); sprite-2 never has one.
  EXPECT_EQ(stats["vehicles"]["sprite-1"]["samples_from_initial"], kFirstStateStepNs / kStepNs + 1);
  EXPECT_EQ(stats["vehicles"]["sprite-2"]["samples_from_initial"], kSteps);
}

TEST(EnvironmentFederate, AirPropertiesMatchUs76AtTheRecordedAltitudes) {
  const auto& r = runs();
  ASSERT_EQ(r.status[0], 0) << r.log(0);
  // z of every recorded VehicleState of sprite-1 by valid time.
  std::map<long long, double> z_at;
  for (const auto& row : query(r.db(), "SELECT valid_ns, json_extract(json,'$.position_ned_m[2]') "
                                       "FROM samples WHERE topic='VehicleState' AND key='sprite-1'")) {
    const auto bar = row.find('|');
    z_at[std::stoll(row.substr(0, bar))] = std::stod(row.substr(bar + 1));
  }
  ASSERT_EQ(z_at.size(), static_cast<std::size_t>(kSteps - kFirstStateStepNs / kStepNs));
  for (const char* v : {"sprite-1", "sprite-2"}) {
    auto rows = environment_rows(r.db(), v);
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(kSteps));
    int from_state = 0;
    for (const auto& e : rows) {
      // The sample valid at t_k + dt uses the latest state valid at t_k, else the initial
      // position (sprite-1: z = -100 m; sprite-2: the origin).
      double z = std::string(v) == "sprite-1" ? kInitialZ1 : 0.0;
      if (std::string(v) == "sprite-1") {
        auto it = z_at.upper_bound(e.valid_ns - kStepNs);
        if (it != z_at.begin()) {
          z = std::prev(it)->second;
          ++from_state;
        }
      }
      const Air air = us76_troposphere(kGroundMslM - z);
      // 1e-6: both sides evaluate the same closed forms in double precision.
      EXPECT_NEAR(e.j["temperature_k"].get<double>() / air.t_k, 1.0, 1e-6) << v << " " << e.valid_ns;
      EXPECT_NEAR(e.j["pressure_pa"].get<double>() / air.p_pa, 1.0, 1e-6) << v << " " << e.valid_ns;
      EXPECT_NEAR(e.j["density_kgpm3"].get<double>() / air.rho_kgpm3, 1.0, 1e-6) << v << " " << e.valid_ns;
    }
    if (std::string(v) == "sprite-1") {
      EXPECT_EQ(from_state, kSteps - kFirstStateStepNs / kStepNs - 1);
    }
  }
  // The climb is really seen: from 1000 m AGL at 100 m/s, 2520 m at the last state (15.2 s).
  EXPECT_NEAR(z_at.rbegin()->second, -1000.0 - 100.0 * 15.2, 1e-6);
}

// thesis §3.9: 10 m/s along x0 for 0.1 s at t = 15 s (a 1 m impulse).
TEST(EnvironmentFederate, ThesisSquareGustIsInWindExactlyInItsWindow) {
  const auto& r = runs();
  ASSERT_EQ(r.status[0], 0) << r.log(0);
  for (const char* v : {"sprite-1", "sprite-2"}) {
    int in_gust = 0;
    double impulse_m = 0.0;
    for (const auto& e : environment_rows(r.db(), v)) {
      const bool active = e.valid_ns >= 15'000'000'000 && e.valid_ns < 15'100'000'000;
      // wind_ned_mps is the mean wind + gusts (turbulence travels apart, in body axes).
      const auto& w = e.j["wind_ned_mps"];
      const double mean_n = w[0].get<double>();
      const double mean_e = w[1].get<double>();
      const double mean_d = w[2].get<double>();
      EXPECT_NEAR(mean_n, active ? 10.0 : 0.0, 1e-9) << v << " " << e.valid_ns;  // rounding only
      EXPECT_NEAR(mean_e, 3.0, 1e-9) << v << " " << e.valid_ns;  // steady wind, no shear
      EXPECT_NEAR(mean_d, 0.0, 1e-9) << v << " " << e.valid_ns;
      EXPECT_EQ(e.j["active_gusts_mask"].get<long long>(), active ? 1 : 0) << v << " " << e.valid_ns;
      in_gust += active;
      impulse_m += mean_n * 0.01;
    }
    EXPECT_EQ(in_gust, 10) << v;  // 15.00 ... 15.09 s
    EXPECT_NEAR(impulse_m, 1.0, 1e-9) << v;
  }
  EXPECT_EQ(summary(r.run[0])["federates"]["environment"]["stats"]["vehicles"]["sprite-1"]["gust_samples"], 10);
}

TEST(EnvironmentFederate, TurbulenceHasTheConfiguredIntensity) {
  const auto& r = runs();
  ASSERT_EQ(r.status[0], 0) << r.log(0);
  // sprite-1 flies at ~102 m/s through L = 20 m / 10 m turbulence: correlation times 0.1-0.2 s,
  // ~75 independent samples in 15 s, so the sample RMS is within ~10% of sigma; [0.6, 1.6]
  // still fails for a missing, scaled (e.g. ft/m) or doubled turbulence.
  double sum2[3] = {0, 0, 0}, ang2 = 0;
  std::size_t n = 0;
  for (const auto& e : environment_rows(r.db(), "sprite-1")) {
    for (int i = 0; i < 3; ++i) {
      const double u = e.j["turbulence_linear_body_mps"][i].get<double>();
      sum2[i] += u * u;
      const double p = e.j["turbulence_angular_body_rps"][i].get<double>();
      ang2 += p * p;
    }
    ++n;
  }
  for (int i = 0; i < 3; ++i) {
    const double rms = std::sqrt(sum2[i] / n);
    EXPECT_GT(rms, 0.6 * kSigmaMps[i]) << "component " << i;
    EXPECT_LT(rms, 1.6 * kSigmaMps[i]) << "component " << i;
  }
  // span_m: 2 gives angular components; sigma_w / b ~ 0.25 rad/s order of magnitude.
  const double ang_rms = std::sqrt(ang2 / (3 * n));
  EXPECT_GT(ang_rms, 0.01);
  EXPECT_LT(ang_rms, 10.0);
}

TEST(EnvironmentFederate, RepeatedAndInProcessRunsAreIdentical) {
  const auto& r = runs();
  for (int i = 0; i < 3; ++i) ASSERT_EQ(r.status[i], 0) << r.log(i);
  auto s0 = summary(r.run[0]), s1 = summary(r.run[1]), s2 = summary(r.run[2]);
  EXPECT_EQ(s0["digest"], s1["digest"]);
  EXPECT_EQ(s0["digest"], s2["digest"]);
  for (const char* f : {"environment", "vehicle_stub/sprite-1"}) {
    EXPECT_EQ(s0["federates"][f]["digest"], s1["federates"][f]["digest"]) << f;
    EXPECT_EQ(s0["federates"][f]["digest"], s2["federates"][f]["digest"]) << f;
  }
  const std::string rows =
      "SELECT topic, source, seq, step, valid_ns, key, cdr FROM samples "
      "WHERE topic='EnvironmentSample' ORDER BY id";
  auto rows0 = query(r.db(0), rows);
  EXPECT_EQ(rows0.size(), static_cast<std::size_t>(2 * kSteps));
  EXPECT_EQ(rows0, query(r.db(1), rows));
  EXPECT_EQ(rows0, query(r.db(2), rows));
}

TEST(EnvironmentFederate, ValidateRejectsBadEnvironmentAndVehiclesSections) {
  TempDir dir("envfed-validate");
  struct Case {
    std::string environment_extra, vehicles, where;
  };
  // Line numbers in scenario(): `vehicles:` is line 13; the environment keys end on line 21.
  const Case cases[] = {
      {"", "vehicles: [sprite-1]\n", "bad.yaml:13:11: vehicles: expected a mapping"},
      {"", "vehicles:\n  sprite-1: {initial: {position_ned_m: [0, 0]}}\n",
       "bad.yaml:14:40: vehicles.sprite-1.initial.position_ned_m: expected a list of 3"},
      {"  ground_altitude_msl_m_typo: 1\n", "", "bad.yaml:22:3: environment.ground_altitude_msl_m_typo: expected a known key"},
  };
  for (const auto& c : cases) {
    auto s = dir.file("bad.yaml", scenario(123, c.environment_extra, c.vehicles));
    const std::string log = dir.path() + "/validate.log";
    std::remove(log.c_str());
    EXPECT_EQ(run_skyfed({"validate", s}, log, 60s), 2) << read_text(log);
    EXPECT_NE(read_text(log).find(c.where), std::string::npos) << read_text(log);
  }
  // The good scenario validates.
  auto good = dir.file("good.yaml", scenario(124));
  EXPECT_EQ(run_skyfed({"validate", good}, dir.path() + "/good.log", 60s), 0)
      << read_text(dir.path() + "/good.log");
}
