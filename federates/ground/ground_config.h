// The `ground:` section of a scenario (DESIGN.md "A scenario, sketched"; issue 8): HTTP address,
// archive, event rules, heartbeat and UDP bridge, read through ConfigNode so that bad input names
// file:line:col, key and what was expected (DESIGN.md "Bad input").
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/config.h"
#include "ground/ground_types.h"

namespace skyfed::ground {

struct HostPort {
  std::string host;  // dotted IPv4 or "localhost"
  int port = 0;      // 0: any free port (HTTP / listen only)
};

// Parses "127.0.0.1:8080"; returns nullopt with *why on error.
std::optional<HostPort> parse_host_port(const std::string& text, bool allow_port_zero,
                                        std::string* why = nullptr);
bool is_loopback_host(const std::string& host);  // 127.0.0.0/8 or "localhost"

struct UdpBridgeSettings {
  bool enabled = false;
  HostPort forward{"127.0.0.1", 10015};  // where each received packet's bytes are sent
  HostPort listen{"127.0.0.1", 10025};   // where telecommand requests are accepted
  bool allow_non_loopback = false;       // both ends must be loopback unless true
};

// Whether the federate serves the web page: `http` given -> on, `http: off` -> off, absent ->
// on in realtime pacing only (an afap run has nobody watching).
enum class WebMode { kAuto, kOn, kOff };

// One scripted operator command (`commands: [{at: 30s, command: hold_here, args: {}}]`),
// submitted at the first ground step at or after `at_ns` exactly as an operator's would be.
// Checked against the command dictionary by the federate (which has it), at `node`.
struct ScriptedCommand {
  SimTimeNs at_ns = 0;  // [ns] simulated time
  std::string name;
  std::vector<std::pair<std::string, std::string>> args;  // values as written
  std::optional<core::ConfigNode> node;                   // for the error position
};

struct GroundSettings {
  HostPort http{"127.0.0.1", 8080};
  WebMode web = WebMode::kAuto;
  double web_update_hz = 10.0;            // [1/s wall time] at most this many page updates
  std::vector<std::string> plots;         // parameters plotted when the page opens ("" : defaults)
  std::vector<ScriptedCommand> commands;  // in time order (stable for equal times)
  std::string web_assets;                 // "" : found at run time (see WebServer)
  std::string archive_path = "ground.sqlite";
  int archive_batch_packets = 200;
  SimTimeNs archive_batch_time_ns = core::kNsPerS;  // [ns]
  double stale_factor = 3.0;                        // k x packet period
  SimTimeNs los_timeout_ns = 2 * core::kNsPerS;     // [ns]
  int history_samples = 2000;
  SimTimeNs heartbeat_period_ns = core::kNsPerS;             // [ns] 0: off
  SimTimeNs command_verify_timeout_ns = 10 * core::kNsPerS;  // [ns]
  UdpBridgeSettings udp_bridge;
};

// Reads the `ground:` mapping (all keys optional, unknown keys rejected). Throws ConfigError.
GroundSettings load_ground_settings(const core::ConfigNode& node);

}  // namespace skyfed::ground
