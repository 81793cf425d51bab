// The orchestrator over DDS (DESIGN.md "The time protocol"): membership, scenario distribution,
// roster matching, the step barrier with per-writer sample counts, pacing, run control, fault
// policies and the final drain step; spawns the federates placed on this host.
#pragma once
#include <spdlog/logger.h>

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "core/bundle.h"
#include "core/scenario.h"
#include "run_result.h"

namespace skyfed::orchestrator {

struct RunOptions {
  std::string run_dir;
  std::string bin_dir;        // where federate executables live
  bool spawn_local = true;    // `skyfed run` spawns; `skyfed orchestrate` does not
  bool progress = false;      // live progress line on stderr
  std::string interface_address;  // udp profile
  std::vector<std::string> peers;
};

// Called about twice a second with a one-line status (for the live progress line), and with a
// federate's notice for the operator as "\n<name>: <text>" (printed on a line of its own).
using ProgressFn = std::function<void(const std::string&)>;

class Orchestrator {
 public:
  Orchestrator(core::FederationConfig federation, core::ScenarioBundle bundle, RunOptions options,
               std::shared_ptr<spdlog::logger> log);
  ~Orchestrator();
  RunResult run(std::atomic<int>& signal, const ProgressFn& progress = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyfed::orchestrator
