// summary.json of a run.
#include "run_result.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "core/rng.h"

namespace skyfed::orchestrator {

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string progress_line(std::int64_t sim_ns, std::int64_t duration_ns, double running_wall_s,
                          const std::string& state,
                          const std::map<std::string, std::string>& statuses) {
  const double sim = core::to_seconds(sim_ns);
  char head[128];
  std::snprintf(head, sizeof head, "t=%8.2fs of %.0fs  %6.1fx real time  %s", sim,
                core::to_seconds(duration_ns), running_wall_s > 0 ? sim / running_wall_s : 0.0,
                state.c_str());
  std::string line = head;
  for (const auto& [name, text] : statuses)
    if (!text.empty()) line += "  | " + name + ": " + text;
  return line;
}

RunResult RunResult::begin(const core::FederationConfig& fed, const std::string& mode) {
  RunResult r;
  r.scenario = fed.name;
  r.seed = fed.seed;
  r.mode = mode;
  r.pacing = fed.pacing == core::Pacing::kAfap ? "afap" : "realtime";
  r.speed = fed.speed;
  r.step_ns = fed.step_ns;
  r.steps_total = static_cast<std::uint64_t>(fed.total_steps());
  return r;
}

std::uint64_t RunResult::overall_digest() const {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const auto& [name, f] : federates) {
    const std::string item = name + "=" + hex64(f.digest) + ";";
    h = core::fnv1a64(item, h);
  }
  return h;
}

void write_summary(const RunResult& r, const std::string& path) {
  nlohmann::ordered_json j;
  j["scenario"] = r.scenario;
  j["run_id"] = r.run_id;
  j["seed"] = r.seed;
  j["mode"] = r.mode;
  j["pacing"] = r.pacing;
  j["speed"] = r.speed;
  j["outcome"] = r.outcome;
  j["reason"] = r.reason;
  j["steps_completed"] = r.steps_completed;
  j["steps_total"] = r.steps_total;
  j["step_ns"] = r.step_ns;
  j["sim_time_s"] = r.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["running_wall_s"] = r.running_wall_s;
  j["speed_vs_realtime"] = r.running_wall_s > 0 ? r.sim_time_s / r.running_wall_s : 0.0;
  j["step_wall_us"] = r.steps_completed ? r.running_wall_s * 1e6 / r.steps_completed : 0.0;
  j["max_rss_kb"] = r.max_rss_kb;
  j["overruns"] = {{"count", r.overruns}, {"max_late_ms", r.max_late_ms}};
  j["express_grants"] = r.express_grants;
  j["digest"] = hex64(r.overall_digest());
  auto& feds = j["federates"];
  feds = nlohmann::ordered_json::object();
  for (const auto& [name, f] : r.federates) {
    nlohmann::ordered_json fj;
    fj["digest"] = hex64(f.digest);
    fj["samples_published"] = f.samples;
    fj["steps"] = f.steps;
    fj["ok"] = f.ok;
    fj["reported"] = f.reported;
    fj["error"] = f.error;
    fj["incarnations"] = f.incarnations;
    fj["dropped_at_steps"] = f.dropped_at_steps;
    fj["rejoined_at_steps"] = f.rejoined_at_steps;
    if (f.exit_status >= 0) fj["exit_status"] = f.exit_status;
    if (f.max_rss_kb > 0) fj["max_rss_kb"] = f.max_rss_kb;
    try {
      fj["stats"] = nlohmann::ordered_json::parse(f.stats_json);
    } catch (const std::exception&) {
      fj["stats"] = f.stats_json;
    }
    feds[name] = fj;
  }
  j["commands"] = r.commands;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << j.dump(2) << "\n";
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot write " + path);
}

}  // namespace skyfed::orchestrator
