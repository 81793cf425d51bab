// What a run leaves behind: outcome, timing, per-federate digests and statistics; written as
// summary.json in the run directory (DESIGN.md "Runs").
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/scenario.h"

namespace skyfed::orchestrator {

struct FederateResult {
  std::string name;
  std::uint64_t digest = 0;
  std::uint64_t samples = 0;
  std::uint64_t steps = 0;
  bool ok = false;
  bool reported = false;
  std::string error;
  std::string stats_json = "{}";
  std::uint32_t incarnations = 0;
  std::vector<std::uint64_t> dropped_at_steps;
  std::vector<std::uint64_t> rejoined_at_steps;
  int exit_status = -1;  // for spawned processes
  long max_rss_kb = 0;    // peak resident memory of its process (spawned ones)
};

struct RunResult {
  std::string scenario;
  std::string run_id;
  std::uint64_t seed = 0;
  std::string mode;      // "processes" | "in-process"
  std::string pacing;    // "afap" | "realtime"
  double speed = 1.0;
  std::string outcome = "aborted";  // finished | completed (a federate ended it) | stopped | aborted
  std::string reason;
  std::uint64_t steps_completed = 0;
  std::uint64_t steps_total = 0;
  std::int64_t step_ns = 0;
  double sim_time_s = 0;
  double wall_time_s = 0;
  double running_wall_s = 0;  // wall time of the stepping alone (no start-up, no drain)
  long max_rss_kb = 0;        // peak resident memory of the orchestrator process
  std::uint64_t overruns = 0;
  std::uint64_t express_grants = 0;  // grants written by the orchestrator's express lane
  double max_late_ms = 0;
  std::map<std::string, FederateResult> federates;
  std::vector<std::string> commands;

  // A result for a run of `federation` about to start, in `mode`.
  static RunResult begin(const core::FederationConfig& federation, const std::string& mode);

  // FNV-1a over "name=digest" of every federate, in name order.
  std::uint64_t overall_digest() const;
  int exit_code() const { return outcome == "aborted" ? 1 : 0; }
};

// The live progress line: simulated time of the total, speed versus wall clock, the run state,
// then each federate's status text that is not empty ("name: text", in name order).
std::string progress_line(std::int64_t sim_ns, std::int64_t duration_ns, double running_wall_s,
                          const std::string& state,
                          const std::map<std::string, std::string>& statuses);

// Writes summary.json (pretty JSON). Throws on I/O failure.
void write_summary(const RunResult& result, const std::string& path);
std::string hex64(std::uint64_t v);

}  // namespace skyfed::orchestrator
