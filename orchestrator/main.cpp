// The `skyfed` command: run, orchestrate, validate, control, report (DESIGN.md "Runs").
#include <CLI/CLI.hpp>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>

#include <nlohmann/json.hpp>

#include "core/bundle.h"
#include "core/log.h"
#include "dds/endpoints.h"
#include "federate_types.h"
#include "in_process.h"
#include "orchestrator.h"

namespace fs = std::filesystem;
using namespace skyfed;

namespace {

std::atomic<int> g_signal{0};
void on_signal(int sig) {
  if (g_signal) std::_Exit(130);  // a second Ctrl-C: give up at once
  g_signal = sig;
}

std::string exe_dir() {
  std::error_code ec;
  return fs::read_symlink("/proc/self/exe", ec).parent_path().string();
}

std::string default_run_dir(const std::string& scenario) {
  std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return "runs/" + scenario + "-" + stamp;
}

struct Loaded {
  core::ConfigNode root = core::ConfigNode::load_string("{}", "-");
  core::FederationConfig fed;
};

// Parses and validates everything; prints the error and returns nullopt on bad input.
std::optional<Loaded> load_and_validate(const std::string& path) {
  try {
    Loaded l;
    l.root = core::ConfigNode::load_file(path);
    l.fed = core::parse_federation(l.root);
    orchestrator::validate_federates(l.fed, l.root);
    return l;
  } catch (const core::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return std::nullopt;
  }
}

void write_versions(const std::string& run_dir, const core::FederationConfig& fed) {
  std::ofstream out(run_dir + "/versions.json");
  out << "{\n  \"skyfed\": \"0.1.0\",\n  \"fastdds\": \"2.9.1\",\n  \"seed\": " << fed.seed
      << ",\n  \"compiler\": \"" << __VERSION__ << "\"\n}\n";
}

// The mission's radio and ground picture from the federates' finish() statistics, when the run
// had them (link, onboard telemetry, ground, guidance): what a user checks first after a run.
void print_mission_summary(const orchestrator::RunResult& r) {
  for (const auto& [name, f] : r.federates) {
    const auto j = nlohmann::json::parse(f.stats_json, nullptr, false);
    if (!j.is_object()) continue;
    const std::string type = name.substr(0, name.find('/'));
    if (type == "link" && j.contains("vehicles")) {
      for (const auto& [vehicle, dirs] : j["vehicles"].items())
        for (const char* d : {"downlink", "uplink"}) {
          if (!dirs.contains(d)) continue;
          const auto& s = dirs[d];
          std::cerr << "  " << d << " (" << vehicle << "): " << s.value("offered_frames", 0)
                    << " frames offered, " << s.value("delivered_frames", 0) << " delivered, "
                    << s.value("dropped_frames", 0) << " dropped, "
                    << s.value("queued_frames", 0) + s.value("in_flight_frames", 0)
                    << " still queued\n";
        }
    }
    if (type == "vehicle" && j.contains("onboard")) {
      const auto& o = j["onboard"];
      std::uint64_t stored = 0, dropped = 0;
      if (o.contains("apids"))
        for (const auto& [apid, a] : o["apids"].items()) {
          stored += a.value("stored", 0ull);
          dropped += a.value("dropped_store", 0ull);
        }
      std::cerr << "  onboard (" << name << "): " << stored << " packets stored during silence, "
                << o.value("frames_playback", 0) << " frames played back, " << dropped
                << " dropped from the store, " << o.value("store_packets", 0) << " left\n";
    }
    if (type == "ground" && j.contains("packets")) {
      std::int64_t missing = 0, stored = 0;
      for (const auto& [packet, p] : j["packets"].items()) {
        missing += p.value("missing", 0ll);
        stored += p.value("received_stored", 0ll);
      }
      std::cerr << "  ground: " << j.value("packets_received", 0) << " packets received ("
                << stored << " played back), " << missing << " missing, LOS "
                << j.value("los_count", 0) << "x";
      if (j.contains("events")) {
        std::cerr << ", events:";
        for (const auto& [kind, n] : j["events"].items()) std::cerr << " " << kind << " " << n;
      }
      std::cerr << "\n";
    }
    if (type == "guidance" && j.contains("final_mode"))
      std::cerr << "  " << name << ": final mode " << j["final_mode"].get<std::string>() << ", "
                << j.value("accepted", 0) << " uplink commands accepted, "
                << j.value("rejected", 0) << " rejected\n";
  }
}

void print_summary(const orchestrator::RunResult& r, const std::string& run_dir) {
  std::cerr << "\n" << r.scenario << ": " << r.outcome;
  if (!r.reason.empty()) std::cerr << " (" << r.reason << ")";
  std::cerr << "\n  simulated " << r.sim_time_s << " s in " << r.wall_time_s << " s wall ("
            << (r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0) << "x real time), "
            << r.steps_completed << "/" << r.steps_total << " steps\n";
  if (r.overruns) std::cerr << "  overruns: " << r.overruns << " (max " << r.max_late_ms << " ms late)\n";
  print_mission_summary(r);
  std::cerr << "  digest " << orchestrator::hex64(r.overall_digest()) << "\n";
  for (const auto& [name, f] : r.federates) {
    std::cerr << "    " << name << " " << orchestrator::hex64(f.digest) << " (" << f.samples
              << " samples)";
    if (!f.error.empty()) std::cerr << " error: " << f.error;
    if (!f.dropped_at_steps.empty()) std::cerr << " dropped at step " << f.dropped_at_steps.front();
    std::cerr << "\n";
  }
  std::cerr << "  run directory: " << run_dir << "  (summary.json, run.sqlite, logs/)\n";
}

int report_command(const std::string& run_dir, const std::string& out);
bool g_report_after_run = false;  // skyfed run --report
int g_domain_override = -1;       // skyfed run --domain N

int run_command(const std::string& scenario_path, std::string out_dir, bool in_process,
                bool spawn, int pacing_override, double speed, bool quiet,
                const std::string& iface, const std::vector<std::string>& peers) {
  auto loaded = load_and_validate(scenario_path);
  if (!loaded) return core::kExitBadInput;
  auto& fed = loaded->fed;
  if (pacing_override == 1) fed.pacing = core::Pacing::kAfap;
  if (pacing_override == 2) fed.pacing = core::Pacing::kRealtime;
  if (speed > 0) fed.speed = speed;
  if (g_domain_override >= 0) fed.domain = g_domain_override;
  core::ScenarioBundle bundle;
  try {
    bundle = core::collect_bundle(scenario_path);
  } catch (const core::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return core::kExitBadInput;
  }
  if (out_dir.empty()) out_dir = default_run_dir(fed.name);
  fs::create_directories(out_dir + "/logs");
  out_dir = fs::canonical(out_dir).string();
  const std::string resolved = core::materialize_bundle(bundle, out_dir + "/scenario");
  write_versions(out_dir, fed);
  auto log = core::make_logger("orchestrator", out_dir + "/logs/orchestrator.log");
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  orchestrator::ProgressFn progress;
  const bool tty = ::isatty(STDERR_FILENO);
  if (!quiet)
    progress = [tty](const std::string& line) {
      const bool notice = !line.empty() && line[0] == '\n';
      const std::string text = notice ? line.substr(1) : line;
      if (!tty) {
        std::cerr << text << "\n";
        return;
      }
      // A notice stays on its own line; the progress line is redrawn in place, cut to the
      // terminal's width so that the carriage return lands on its first column.
      if (notice) {
        std::cerr << "\r\033[K" << text << "\n" << std::flush;
        return;
      }
      struct winsize ws {};
      std::size_t width = 100;
      if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 10) width = ws.ws_col - 1;
      std::cerr << "\r\033[K" << text.substr(0, width) << std::flush;
    };
  orchestrator::RunResult result;
  if (in_process) {
    // The in-process mode reads the scenario materialised in the run directory, as a remote
    // federate would.
    auto root = core::ConfigNode::load_file(resolved);
    result = orchestrator::run_in_process(fed, root, out_dir, g_signal, progress);
  } else {
    orchestrator::RunOptions opt{out_dir, exe_dir(), spawn, !quiet, iface, peers};
    orchestrator::Orchestrator orch(fed, bundle, opt, log);
    result = orch.run(g_signal, progress);
  }
  if (tty && !quiet) std::cerr << "\n";
  orchestrator::write_summary(result, out_dir + "/summary.json");
  if (!quiet) print_summary(result, out_dir);
  if (g_report_after_run) {
    const int status = report_command(out_dir, "");
    if (status != 0) std::cerr << "  the report failed (exit status " << status << ")\n";
  }
  return result.exit_code();
}

int control_command(const std::string& command, const std::vector<std::string>& args, int domain,
                    const std::string& profile, const std::string& target) {
  skyfed::dds::ParticipantOptions po{domain, profile, "", {}, "skyfed-control"};
  skyfed::dds::Participant participant(po);
  skyfed::dds::ControlWriter<skyfed::msg::RunCommand> w(participant, skyfed::dds::control::kCommand, skyfed::dds::QosClass::kStream);
  skyfed::dds::ControlReader<skyfed::msg::RunState> state(participant, skyfed::dds::control::kRunState,
                                          skyfed::dds::QosClass::kDurableLatest);
  // Wait for the orchestrator's command reader (bounded).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  eprosima::fastdds::dds::PublicationMatchedStatus st;
  while (true) {
    w.get()->get_publication_matched_status(st);
    if (st.current_count > 0) break;
    if (std::chrono::steady_clock::now() > deadline) {
      std::cerr << "no running federation found on domain " << domain << "\n";
      return 1;
    }
    std::unique_lock lock(state.mutex());
    state.cv().wait_for(lock, std::chrono::milliseconds(50));
  }
  skyfed::msg::RunCommand c;
  const auto id = static_cast<std::uint64_t>(
      std::chrono::system_clock::now().time_since_epoch().count() & 0x7fffffffffffffffll);
  c.id(id);
  c.command(command);
  c.target(target);
  std::string joined;
  for (const auto& a : args) joined += (joined.empty() ? "" : " ") + a;
  c.arguments(joined);
  w.write(c);
  while (std::chrono::steady_clock::now() < deadline) {
    auto s = state.next(std::chrono::milliseconds(100));
    if (s && s->last_command_id() >= id) {
      std::cout << command << ": taken at step " << s->step() << "\n";
      return 0;
    }
  }
  std::cerr << command << ": sent, but the orchestrator did not confirm within 10 s\n";
  return 1;
}

#ifndef SKYFED_REPORT_SCRIPT
#define SKYFED_REPORT_SCRIPT "tools/report/skyfed_report.py"
#endif

// `skyfed report RUN_DIR [--out DIR]`: runs the report generator (docs/report.md) with Debian's
// python3; the script is SKYFED_REPORT_SCRIPT from the environment, else the source tree's.
int report_command(const std::string& run_dir, const std::string& out) {
  if (!fs::is_directory(run_dir)) {
    std::cerr << "skyfed report: " << run_dir << ": no such run directory\n";
    return core::kExitBadInput;
  }
  if (!fs::is_regular_file(fs::path(run_dir) / "run.sqlite")) {
    std::cerr << "skyfed report: " << run_dir << ": no run.sqlite (not a run directory)\n";
    return core::kExitBadInput;
  }
  const char* env = std::getenv("SKYFED_REPORT_SCRIPT");
  const std::string script = env && *env ? env : SKYFED_REPORT_SCRIPT;
  if (!fs::is_regular_file(script)) {
    std::cerr << "skyfed report: report script " << script
              << " not found (set SKYFED_REPORT_SCRIPT)\n";
    return 1;
  }
  std::vector<std::string> args{"/usr/bin/python3", script, run_dir};
  if (!out.empty()) args.insert(args.end(), {"--out", out});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    std::perror("skyfed report: fork");
    return 1;
  }
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    std::perror("skyfed report: /usr/bin/python3");
    std::_Exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

int main(int argc, char** argv) {
  orchestrator::register_all_federate_types();
  CLI::App app{"skyfed: a distributed flight-simulation federation"};
  app.require_subcommand(1);

  std::string scenario, out_dir, iface, target, profile = "local";
  std::vector<std::string> peers, control_args;
  bool in_process = false, realtime = false, afap = false, quiet = false;
  double speed = 0;
  int domain = 0;

  auto* run = app.add_subcommand("run", "run a scenario: spawn its local federates and orchestrate");
  run->add_option("scenario", scenario, "scenario YAML")->required();
  run->add_option("--out", out_dir, "run directory (default runs/<scenario>-<time>/)");
  run->add_flag("--in-process", in_process, "every federate in this process (embedded mode)");
  run->add_flag("--realtime", realtime, "pace at wall-clock speed (overrides the scenario)");
  run->add_flag("--afap", afap, "as fast as possible (overrides the scenario)");
  run->add_option("--speed", speed, "speed factor for realtime pacing");
  run->add_flag("--quiet", quiet, "no progress line or summary");
  run->add_option("--domain", g_domain_override,
                  "DDS domain id instead of the scenario's federation.domain (two runs at once)")
      ->check(CLI::Range(0, 232));
  run->add_flag("--report", g_report_after_run,
                "write the HTML report (skyfed report) into RUN_DIR/report at the end");

  auto* orch = app.add_subcommand("orchestrate", "orchestrator only; federates start elsewhere");
  orch->add_option("scenario", scenario, "scenario YAML")->required();
  orch->add_option("--out", out_dir, "run directory");
  orch->add_option("--interface", iface, "udp profile: this host's address");
  orch->add_option("--peer", peers, "udp profile: another host's address (repeatable)");
  orch->add_flag("--quiet", quiet, "no progress line or summary");

  auto* validate = app.add_subcommand("validate", "validate a scenario (exit 0 valid, 2 invalid)");
  validate->add_option("scenario", scenario, "scenario YAML")->required();

  auto* control = app.add_subcommand("control", "pause | resume | stop | silence a running federation");
  std::string command;
  control->add_option("command", command, "pause, resume, stop or silence")
      ->required()
      ->check(CLI::IsMember({"pause", "resume", "stop", "silence"}));
  control->add_option("args", control_args, "arguments (silence: on|off [downlink|uplink|both])");
  control->add_option("--domain", domain, "DDS domain of the federation")->required();
  control->add_option("--profile", profile, "DDS profile");
  control->add_option("--target", target, "federate the command is for (silence: link)");

  std::string run_dir, report_out;
  auto* report = app.add_subcommand("report", "HTML report and PNG plots of a run directory");
  report->add_option("run_dir", run_dir, "run directory (skyfed run ... --out DIR)")->required();
  report->add_option("--out", report_out, "output directory (default RUN_DIR/report)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : core::kExitBadInput;
  }
  try {
    if (*validate) {
      auto loaded = load_and_validate(scenario);
      if (!loaded) return core::kExitBadInput;
      try {
        core::collect_bundle(scenario);
      } catch (const core::ConfigError& e) {
        std::cerr << e.what() << "\n";
        return core::kExitBadInput;
      }
      std::cout << scenario << ": valid (" << loaded->fed.federates.size() << " federates, "
                << loaded->fed.total_steps() << " steps of "
                << core::format_duration(loaded->fed.step_ns) << ")\n";
      return 0;
    }
    if (*run)
      return run_command(scenario, out_dir, in_process, true, afap ? 1 : realtime ? 2 : 0, speed,
                         quiet, "", {});
    if (*orch) return run_command(scenario, out_dir, false, false, 0, 0, quiet, iface, peers);
    if (*control) return control_command(command, control_args, domain, profile, target);
    if (*report) return report_command(run_dir, report_out);
  } catch (const core::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return core::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "skyfed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
