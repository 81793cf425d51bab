// Step-protocol client: hello -> scenario -> configure -> roster match -> ready -> (grant ->
// completeness -> step -> done)* -> report (docs/protocol.md "Sequence").
#include "dds/protocol.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

#include "core/bundle.h"
#include "dds/endpoints.h"
#include "dds/registry.h"
#include "dds/runtime.h"

namespace skyfed::dds {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

template <class Seq>
void assign_strings(Seq& seq, const std::vector<std::string>& values) {
  seq.clear();
  for (const auto& v : values) seq.push_back(v);
}

// Expected matched remote endpoints for each of our topics, from the roster.
struct Expected {
  std::map<std::string, int> readers;  // our reader of topic -> remote writers
  std::map<std::string, int> writers;  // our writer of topic -> remote readers
};

Expected expected_from(const msg::Roster& roster, const std::string& self,
                       const std::vector<std::string>& inputs,
                       const std::vector<std::string>& outputs) {
  Expected e;
  // A federate that reads a topic it also writes matches its own endpoint too.
  auto both = [&](const std::string& t) {
    return std::find(inputs.begin(), inputs.end(), t) != inputs.end() &&
           std::find(outputs.begin(), outputs.end(), t) != outputs.end();
  };
  for (const auto& t : inputs) e.readers[t] = both(t) ? 1 : 0;
  for (const auto& t : outputs) e.writers[t] = both(t) ? 1 : 0;
  for (const auto& entry : roster.entries()) {
    if (entry.name() == self) continue;
    for (const auto& t : entry.outputs())
      if (e.readers.count(t.to_string())) ++e.readers[t.to_string()];
    for (const auto& t : entry.inputs())
      if (e.writers.count(t.to_string())) ++e.writers[t.to_string()];
  }
  return e;
}

}  // namespace

ProtocolClient::ProtocolClient(ParticipantOptions options, std::string name, std::uint64_t token,
                               std::string host, std::shared_ptr<spdlog::logger> log)
    : options_(std::move(options)),
      name_(std::move(name)),
      token_(token),
      host_(std::move(host)),
      log_(std::move(log)) {}

int ProtocolClient::run(std::int64_t join_timeout_ns, const std::string& run_dir,
                        std::atomic<int>& signal) {
  Participant participant(options_);
  ControlWriter<msg::FederateHello> hello_w(participant, control::kHello, QosClass::kDurableLatest);
  ControlReader<msg::ScenarioDistribution> scenario_r(participant, control::kScenario,
                                                      QosClass::kDurableLatest);
  ControlReader<msg::RunState> state_r(participant, control::kRunState, QosClass::kDurableLatest);
  // The grant fast path's lock and its off switch outlive the readers whose handlers use them.
  std::mutex step_mutex;
  bool stepping_closed = false;  // guarded by step_mutex
  ControlReader<msg::StepGrant> grant_r(participant, control::kGrant, QosClass::kStream);
  // After grant_r, so that its handler (which pokes grant_r) goes first.
  ControlReader<msg::Roster> roster_r(participant, control::kRoster, QosClass::kDurableLatest);
  ControlWriter<msg::StepDone> done_w(participant, control::kDone, QosClass::kStream);
  ControlWriter<msg::FederateReport> report_w(participant, control::kReport,
                                              QosClass::kDurableLatest);

  msg::FederateHello hello;
  hello.name(name_);
  hello.host(host_);
  hello.pid(static_cast<std::int32_t>(::getpid()));
  hello.token(token_);
  hello.version("skyfed 0.1.0");
  hello.configured(false);
  hello_w.write(hello);
  log_->info("joined domain {} with profile {}; waiting for the scenario", options_.domain,
             options_.profile);

  const auto join_deadline = Clock::now() + std::chrono::nanoseconds(join_timeout_ns);
  std::optional<msg::ScenarioDistribution> scenario;
  while (!scenario) {
    if (signal) return kExitInterrupted;
    if (Clock::now() > join_deadline) {
      log_->error("no scenario from an orchestrator within the join timeout");
      return kExitOrchestratorLost;
    }
    scenario = scenario_r.next(100ms);
  }
  const std::string run_id = scenario->run_id().to_string();

  // Materialise the scenario and its files, then configure from them.
  core::ScenarioBundle bundle;
  bundle.scenario_name = scenario->scenario_name();
  bundle.scenario_yaml = scenario->scenario_yaml();
  for (const auto& f : scenario->files()) bundle.files.push_back({f.path().to_string(), f.content().to_string()});
  std::string work = run_dir.empty() ? std::filesystem::temp_directory_path().string() : run_dir;
  work += "/federates/" + core::federate_file_name(name_) + "-" + std::to_string(::getpid());
  std::unique_ptr<Federate> federate;
  DdsTransport transport(participant);
  Ports ports(&transport, name_);
  FederateConfig cfg{name_, "", "", 1, {}, core::ConfigNode::load_string("{}", "-"), log_,
                     run_dir, false};
  try {
    const std::string path = core::materialize_bundle(bundle, work);
    cfg.scenario = core::ConfigNode::load_file(path);
    cfg.federation = core::parse_federation(cfg.scenario);
    // The pacing the orchestrator runs with (the command line may override the scenario's);
    // e.g. the ground starts its web page in realtime runs.
    cfg.federation.pacing = scenario->realtime() ? core::Pacing::kRealtime : core::Pacing::kAfap;
    if (scenario->speed() > 0) cfg.federation.speed = scenario->speed();
    const core::FederateEntry* entry = cfg.federation.find(name_);
    if (!entry) cfg.scenario.at("federates").fail("an entry for this federate '" + name_ + "'");
    cfg.type = entry->type;
    cfg.instance = entry->instance;
    cfg.period = entry->period;
    federate = make_federate(cfg.type);
    federate->configure(cfg, ports);
  } catch (const std::exception& e) {
    log_->error("configuration failed: {}", e.what());
    hello.error(std::string(e.what()).substr(0, 511));
    hello_w.write(hello);
    hello_w.wait_acked(2s);
    transport.close();
    return core::kExitBadInput;
  }
  hello.configured(true);
  hello.wants_final_step(federate->wants_final_step());
  assign_strings(hello.inputs(), ports.input_topics());
  assign_strings(hello.outputs(), ports.output_topics());
  hello_w.write(hello);
  log_->info("configured as {} (period {} x {}); {} inputs, {} outputs", cfg.type, cfg.period,
             core::format_duration(cfg.federation.step_ns), hello.inputs().size(),
             hello.outputs().size());

  const std::int64_t dt = cfg.federation.step_ns;
  // Inputs are given up on a little before the orchestrator's step deadline, so that this
  // federate can still say what is missing (log and report) before it is declared lost.
  const auto input_deadline = std::chrono::nanoseconds(cfg.federation.step_deadline_ns) * 9 / 10;
  const std::vector<std::string> inputs = ports.input_topics();
  const std::vector<std::string> outputs = ports.output_topics();
  std::uint32_t ready_version = 0;
  std::optional<msg::Roster> roster;
  std::optional<Expected> expected;
  std::uint64_t steps_done = 0;
  std::string failure;
  int exit_status = kExitFinished;
  std::string last_status;  // the status text last sent on a done
  // The status text is for a display refreshed twice a second: ask for it at most every 250 ms.
  auto next_status_at = std::chrono::steady_clock::now();
  auto matched_all = [&] {
    if (grant_r.matched() < 1) return false;
    for (const auto& [t, n] : expected->readers)
      if (transport.reader_matched(t) < n) return false;
    for (const auto& [t, n] : expected->writers)
      if (transport.writer_matched(t) < n) return false;
    return true;
  };

  // Steps run in one of two threads, never both at once (`step_mutex`):
  // - the fast path, in the DDS listener thread that received the grant: when this federate is
  //   already admitted and every input the grant counts has arrived (on one host the samples of
  //   the previous step are in the same shared-memory port ahead of the grant, so this is the
  //   usual case), the step runs there and the done is written from there: no hand-off to the
  //   main thread, one wake-up per step fewer (docs/benchmarks.md "Federation");
  // - the main loop below otherwise: first grant (admission), inputs still missing (the wait
  //   must not block the thread that delivers them), a signal, a change of membership.
  // The orchestrator grants a step of this federate only after its done of the previous one, so
  // the federate's own steps cannot be reordered between the two paths.
  enum class Verdict { kSkip, kRun, kMain };
  bool admitted = false;  // the incarnation it was admitted as is ports.incarnation()
  auto classify = [&](const msg::StepGrant& g, std::uint32_t* inc) {
    if (g.run_id() != run_id) return Verdict::kSkip;
    *inc = 0;
    for (const auto& m : g.members())
      if (m.name() == name_ && m.token() == token_) *inc = m.incarnation();
    if (*inc == 0 || !admitted || *inc != ports.incarnation()) return Verdict::kMain;
    if (g.final_step()) return federate->wants_final_step() ? Verdict::kRun : Verdict::kSkip;
    if (g.step() % static_cast<std::uint64_t>(cfg.period) != 0) return Verdict::kSkip;
    return Verdict::kRun;
  };
  // The done of a step just run: cumulative counts, digest, status (at most every 250 ms),
  // end request and notice.
  auto write_done = [&](const StepContext& ctx, std::uint32_t inc) {
    msg::StepDone done;
    done.name(name_);
    done.token(token_);
    done.incarnation(inc);
    done.step(ctx.step);
    for (const auto& [topic, count] : ports.published_counts()) {
      msg::WriterCount wc;
      wc.topic(topic);
      wc.source(name_);
      wc.incarnation(inc);
      wc.count(count);
      done.counts().push_back(wc);
    }
    done.digest(ports.digest());
    if (const auto now = std::chrono::steady_clock::now(); now >= next_status_at) {
      next_status_at = now + std::chrono::milliseconds(250);
      std::string status = federate->status_text();
      if (status.size() > 95) status.resize(95);
      if (status != last_status) {
        done.status_changed(true);
        done.status(status);
        last_status = status;
      }
    }
    std::string end = federate->end_request();
    if (end.size() > 159) end.resize(159);
    done.end_request(end);
    std::string notice = federate->take_notice();
    if (notice.size() > 199) notice.resize(199);
    done.notice(notice);
    done_w.write(done);
  };
  // Runs one step of this federate and writes its done; on failure sets `failure`/`exit_status`
  // and returns false. Called with step_mutex held, from either thread: nothing may escape (in
  // the fast path an exception would unwind into the DDS listener).
  auto execute = [&](const msg::StepGrant& g, std::uint32_t inc) {
    StepContext ctx;
    ctx.step = g.step();
    ctx.t_ns = static_cast<std::int64_t>(g.step()) * dt;
    ctx.t_end_ns = g.final_step() ? ctx.t_ns : ctx.t_ns + cfg.period * dt;
    ctx.final_step = g.final_step();
    for (const auto& c : g.commands()) ctx.commands.push_back(c);
    try {
      ports.set_step(&ctx);
      federate->step(ctx);
      ports.set_step(nullptr);
    } catch (const std::exception& e) {
      ports.set_step(nullptr);
      log_->error("step {} failed: {}", ctx.step, e.what());
      failure = std::string("step failed: ") + e.what();
      exit_status = kExitAborted;
      return false;
    }
    ++steps_done;
    try {
      write_done(ctx, inc);
    } catch (const std::exception& e) {
      // E.g. the writer's history stayed full for the whole blocking time.
      log_->error("step {}: its done could not be written: {}", ctx.step, e.what());
      failure = std::string("done not written: ") + e.what();
      exit_status = kExitAborted;
      return false;
    }
    return true;
  };
  // Makes the fast path inert before anything it uses (ports, federate, done_w) goes away, also
  // when run() is left by an exception.
  struct CloseFastPath {
    std::mutex& mutex;
    bool& closed;
    ~CloseFastPath() {
      std::lock_guard lock(mutex);
      closed = true;
    }
  } close_fast_path{step_mutex, stepping_closed};
  grant_r.set_handler([&](const msg::StepGrant& g) {
    std::unique_lock lock(step_mutex, std::try_to_lock);
    // Busy (the main loop is in a step or waiting for its inputs) or closed: queue it.
    if (!lock.owns_lock() || stepping_closed || signal || !cfg.federation.step_in_receive_thread)
      return false;
    std::uint32_t inc = 0;
    try {
      switch (classify(g, &inc)) {
        case Verdict::kSkip: return true;
        case Verdict::kMain: return false;
        case Verdict::kRun: break;
      }
      if (!ports.wait_complete(g, 0, nullptr)) return false;
    } catch (const std::exception&) {
      return false;  // let the main loop meet it
    }
    if (!execute(g, inc)) {
      stepping_closed = true;  // the main loop sees the failure at its next wake-up
      grant_r.poke();
    }
    return true;
  });
  // A new roster must be looked at promptly (rejoin), not at the main loop's next idle wake-up.
  roster_r.set_handler([&](const msg::Roster&) {
    grant_r.poke();
    return false;
  });

  for (;;) {
    {
      std::lock_guard lock(step_mutex);
      if (!failure.empty()) break;  // a step failed in the fast path
      if (signal) {
        log_->warn("interrupted by signal {}", signal.load());
        failure = "interrupted";
        exit_status = kExitInterrupted;
        break;
      }
    }
    // Roster updates: match endpoints, then say ready.
    for (auto& r : roster_r.take_all())
      if (r.run_id() == run_id) roster = r, expected.reset();
    if (roster && roster->version() != ready_version) {
      bool listed = false;
      for (const auto& e : roster->entries()) listed = listed || (e.name() == name_ && e.token() == token_);
      if (listed) {
        if (!expected) expected = expected_from(*roster, name_, inputs, outputs);
        if (matched_all()) {
          ready_version = roster->version();
          hello.roster_version(ready_version);
          hello_w.write(hello);
          log_->debug("endpoints matched for roster {}", ready_version);
        }
      }
    }
    auto grant = grant_r.next(roster && ready_version != roster->version() ? 5ms : 100ms);
    if (!grant) {
      std::lock_guard lock(step_mutex);  // a step may be running in the fast path
      bool ended = false;
      for (const auto& st : state_r.take_all()) {
        if (st.run_id() != run_id) continue;
        if (st.phase() == msg::PHASE_FINISHED || st.phase() == msg::PHASE_ABORTED) {
          ended = true;
          if (st.phase() == msg::PHASE_ABORTED) {
            exit_status = kExitAborted;
            failure = "run aborted: " + st.reason().to_string();
          }
          log_->info("run {}: {}", st.phase() == msg::PHASE_FINISHED ? "finished" : "aborted",
                     st.reason().to_string());
        }
      }
      if (ended) break;
      if (grant_r.ever_matched() > 0 && grant_r.matched() == 0) {
        log_->error("lost the orchestrator (its DDS participant is gone)");
        failure = "orchestrator lost";
        exit_status = kExitOrchestratorLost;
        break;
      }
      if (grant_r.ever_matched() == 0 && Clock::now() > join_deadline) {
        log_->error("no orchestrator matched within the join timeout");
        exit_status = kExitOrchestratorLost;
        failure = "no orchestrator";
        break;
      }
      continue;
    }
    std::unique_lock lock(step_mutex);
    std::uint32_t inc = 0;
    if (classify(*grant, &inc) == Verdict::kSkip) continue;
    if (inc == 0) {
      if (admitted) {
        log_->error("dropped from the federation by the orchestrator at step {}", grant->step());
        failure = "dropped";
        exit_status = kExitAborted;
        break;
      }
      continue;  // not (yet) a member
    }
    if (!admitted || inc != ports.incarnation()) {
      admitted = true;
      ports.set_incarnation(inc);
      ports.set_late_joiner(grant->step() > 0);
      log_->info("admitted at step {} as incarnation {}", grant->step(), inc);
      if (classify(*grant, &inc) == Verdict::kSkip) continue;
    }
    std::string missing;
    if (!ports.wait_complete(*grant, input_deadline.count(), &missing)) {
      log_->error("step {}: inputs incomplete after the step deadline: {}", grant->step(), missing);
      failure = "inputs incomplete: " + missing;
      exit_status = kExitAborted;
      break;
    }
    if (!execute(*grant, inc)) break;
  }
  {
    std::lock_guard lock(step_mutex);
    stepping_closed = true;  // no step in the listener thread from here on
  }

  std::string stats = "{}";
  try {
    stats = federate->finish();
  } catch (const std::exception& e) {
    log_->error("finish failed: {}", e.what());
    if (failure.empty()) failure = e.what();
    exit_status = kExitAborted;
  }
  msg::FederateReport report;
  report.name(name_);
  report.token(token_);
  report.incarnation(ports.incarnation());
  report.digest(ports.digest());
  report.samples_published(ports.samples_published());
  report.steps_done(steps_done);
  report.ok(failure.empty());
  report.error(failure.substr(0, 511));
  report.stats_json(stats.size() < 8191 ? stats : "{\"error\": \"statistics too large\"}");
  report_w.write(report);
  if (exit_status != kExitOrchestratorLost) report_w.wait_acked(2s);
  transport.close();
  log_->info("leaving: {} steps, {} samples, digest {:016x}{}", steps_done,
             ports.samples_published(), ports.digest(), failure.empty() ? "" : " (" + failure + ")");
  return exit_status;
}

}  // namespace skyfed::dds
