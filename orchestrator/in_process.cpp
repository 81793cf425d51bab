// Embedded federation: all federates stepped in one thread over the in-process transport.
#include "in_process.h"

#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "core/log.h"
#include "dds/local_transport.h"
#include "dds/registry.h"

namespace skyfed::orchestrator {

using Clock = std::chrono::steady_clock;

namespace {
void require_type(const core::FederationConfig& fed, const core::ConfigNode& scenario,
                  const core::FederateEntry& f) {
  if (dds::has_federate_type(f.type)) return;
  std::string known;
  for (const auto& t : dds::federate_types()) known += (known.empty() ? "" : ", ") + t;
  scenario.at("federates").at(f.name).fail("a federate of a known type (" + known + "); '" +
                                            f.type + "' is not one");
  (void)fed;
}
}  // namespace

void validate_federates(const core::FederationConfig& fed, const core::ConfigNode& scenario) {
  dds::NullTransport null;
  for (const auto& f : fed.federates) {
    require_type(fed, scenario, f);
    auto federate = dds::make_federate(f.type);
    dds::Ports ports(&null, f.name);
    auto log = spdlog::get("skyfed-validate");
    if (!log) log = core::make_logger("skyfed-validate");
    dds::FederateConfig cfg{f.name, f.type, f.instance, f.period, fed, scenario, log, "", true};
    federate->configure(cfg, ports);
  }
}

RunResult run_in_process(const core::FederationConfig& fed, const core::ConfigNode& scenario,
                         const std::string& run_dir, std::atomic<int>& signal,
                         const ProgressFn& progress) {
  RunResult result = RunResult::begin(fed, "in-process");
  result.run_id = fed.name + "-in-process";
  const auto wall_start = Clock::now();

  struct Slot {
    const core::FederateEntry* entry;
    std::unique_ptr<dds::Ports> ports;
    std::unique_ptr<dds::Federate> federate;
  };
  dds::LocalHub hub;
  dds::LocalTransport transport(hub);
  std::vector<Slot> slots;
  std::filesystem::create_directories(run_dir + "/logs");
  try {
    for (const auto& f : fed.federates) {
      require_type(fed, scenario, f);
      Slot s{&f, std::make_unique<dds::Ports>(&transport, f.name), dds::make_federate(f.type)};
      auto log = core::make_logger(f.name, run_dir + "/logs/" + core::federate_file_name(f.name) + ".log");
      dds::FederateConfig cfg{f.name, f.type, f.instance, f.period, fed, scenario, log, run_dir, false};
      s.federate->configure(cfg, *s.ports);
      result.federates[f.name].name = f.name;
      result.federates[f.name].incarnations = 1;
      slots.push_back(std::move(s));
    }
  } catch (const core::ConfigError&) {
    throw;
  }

  const std::uint64_t total = result.steps_total;
  std::uint64_t k = 0;
  auto last_progress = Clock::now();
  std::string failure;
  std::string end_request;  // first federate's request to end the run ("name: why")
  auto step_all = [&](std::uint64_t step, bool final_step) {
    for (auto& s : slots) {
      if (final_step ? !s.federate->wants_final_step()
                     : step % static_cast<std::uint64_t>(s.entry->period) != 0)
        continue;
      dds::StepContext ctx;
      ctx.step = step;
      ctx.t_ns = static_cast<std::int64_t>(step) * fed.step_ns;
      ctx.t_end_ns = final_step ? ctx.t_ns : ctx.t_ns + s.entry->period * fed.step_ns;
      ctx.final_step = final_step;
      s.ports->set_step(&ctx);
      try {
        s.federate->step(ctx);
      } catch (const std::exception& e) {
        s.ports->set_step(nullptr);
        failure = s.entry->name + " step " + std::to_string(step) + " failed: " + e.what();
        return false;
      }
      s.ports->set_step(nullptr);
      ++result.federates[s.entry->name].steps;
      if (std::string notice = s.federate->take_notice(); !notice.empty() && progress)
        progress("\n" + s.entry->name + ": " + notice);
      std::string end = s.federate->end_request();
      if (!end.empty() && end_request.empty()) end_request = s.entry->name + ": " + end;
    }
    return true;
  };
  bool ok = true;
  const auto run_start = Clock::now();
  while (k < total) {
    if (signal) break;
    if (fed.pacing == core::Pacing::kRealtime) {
      auto target = wall_start + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                     static_cast<double>(k) * fed.step_ns / fed.speed));
      if (Clock::now() < target) std::this_thread::sleep_until(target);
    }
    if (!(ok = step_all(k, false))) break;
    ++k;
    if (!end_request.empty()) break;
    if (progress && Clock::now() - last_progress > std::chrono::milliseconds(500)) {
      last_progress = Clock::now();
      std::map<std::string, std::string> statuses;
      for (const auto& s : slots) {
        std::string text = s.federate->status_text();
        if (text.size() > 95) text.resize(95);
        statuses[s.entry->name] = text;
      }
      progress(progress_line(static_cast<std::int64_t>(k) * fed.step_ns, fed.duration_ns,
                             std::chrono::duration<double>(Clock::now() - run_start).count(),
                             "running (in-process)", statuses));
    }
  }
  result.running_wall_s = std::chrono::duration<double>(Clock::now() - run_start).count();
  if (ok) ok = step_all(k, true);
  for (auto& s : slots) {
    auto& fr = result.federates[s.entry->name];
    try {
      fr.stats_json = s.federate->finish();
      fr.ok = true;
    } catch (const std::exception& e) {
      fr.error = e.what();
    }
    fr.reported = true;
    fr.digest = s.ports->digest();
    fr.samples = s.ports->samples_published();
  }
  result.steps_completed = k;
  result.sim_time_s = core::to_seconds(static_cast<std::int64_t>(k) * fed.step_ns);
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  struct rusage self {};
  ::getrusage(RUSAGE_SELF, &self);
  result.max_rss_kb = self.ru_maxrss;
  if (!ok) {
    result.outcome = "aborted";
    result.reason = failure;
  } else if (k < total && !end_request.empty()) {
    result.outcome = "completed";
    result.reason = end_request;
  } else if (k < total) {
    result.outcome = "stopped";
    result.reason = "interrupted by signal";
  } else {
    result.outcome = "finished";
  }
  return result;
}

}  // namespace skyfed::orchestrator
