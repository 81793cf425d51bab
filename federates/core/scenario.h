// The scenario's federation part: base step, duration, pacing, fault policy, DDS profile and the
// federates with their periods and hosts (DESIGN.md "A scenario, sketched", "The time protocol").
// Each federate validates its own section; this validates what the orchestrator needs.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/time.h"

namespace skyfed::core {

enum class Pacing { kAfap, kRealtime };
enum class LossPolicy { kAbort, kContinue };

struct FederateEntry {
  std::string name;        // "vehicle/sprite-1"
  std::string type;        // "vehicle" (the part before '/')
  std::string instance;    // "sprite-1" (the part after '/', or the type when absent)
  std::int64_t period = 1;  // in base steps
  std::string host = "local";  // "local": spawned by `skyfed run`; anything else: started there
  bool required = true;
  std::vector<std::string> args;  // extra command-line arguments for the spawned process
  int line = 0;            // where it was declared, for later errors
};

struct FederationConfig {
  std::string name;
  std::uint64_t seed = 0;
  int domain = 0;
  SimTimeNs step_ns = 10 * kNsPerMs;
  SimTimeNs duration_ns = 0;
  Pacing pacing = Pacing::kAfap;
  double speed = 1.0;
  LossPolicy on_federate_loss = LossPolicy::kAbort;
  std::string profile = "local";
  SimTimeNs step_deadline_ns = 10 * kNsPerS;  // wall-clock limit for one step's dones
  SimTimeNs join_timeout_ns = 60 * kNsPerS;   // wall-clock limit for every required hello
  // Where a federate process runs its step: in the DDS receive thread that delivered the grant
  // when its inputs are complete (true, the default), or always in its main loop (false:
  // `federation.step_thread: main`, for code that must stay on one thread; one more thread
  // hand-off per step). docs/protocol.md "Threads of a federate process".
  bool step_in_receive_thread = true;
  std::vector<FederateEntry> federates;

  std::int64_t total_steps() const { return duration_ns / step_ns; }
  const FederateEntry* find(const std::string& name) const;
};

// Top-level keys a scenario may have; each section beyond `federation`/`federates` belongs to
// the federates that read it.
const std::vector<std::string>& scenario_sections();

// A federate name as a file name ("vehicle/sprite-1" -> "vehicle_sprite-1"), for logs.
std::string federate_file_name(std::string name);

// Parses and validates name, seed, federation and federates. Throws ConfigError.
FederationConfig parse_federation(const ConfigNode& root);

}  // namespace skyfed::core
