// Orchestrator over DDS (docs/protocol.md): waiting -> initializing -> running <-> paused ->
// stopping -> finished | aborted.
#include "orchestrator.h"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "dds/endpoints.h"
#include "dds/registry.h"
#include "spawner.h"

namespace skyfed::orchestrator {

namespace msg = ::skyfed::msg;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using dds::QosClass;

namespace {

std::string make_run_id(const std::string& scenario) {
  std::random_device rd;
  std::ostringstream out;
  out << scenario << "-" << std::hex << (static_cast<std::uint64_t>(rd()) << 32 | rd());
  return out.str().substr(0, 63);
}

struct Member {
  std::string name;
  std::uint64_t token = 0;
  std::uint32_t incarnation = 0;
  std::int64_t period = 1;
  bool wants_final = false;
  std::map<std::string, std::uint64_t> counts;  // cumulative per topic, from its dones
  std::string status;                           // its latest status text (progress line)
};

}  // namespace

struct Orchestrator::Impl {
  core::FederationConfig fed;
  core::ScenarioBundle bundle;
  RunOptions opt;
  std::shared_ptr<spdlog::logger> log;
  RunResult result;
  std::string run_id;

  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::ControlReader<msg::FederateHello>> hello_r;
  std::unique_ptr<dds::ControlWriter<msg::ScenarioDistribution>> scenario_w;
  std::unique_ptr<dds::ControlWriter<msg::Roster>> roster_w;
  std::unique_ptr<dds::ControlWriter<msg::RunState>> state_w;
  std::unique_ptr<dds::ControlWriter<msg::StepGrant>> grant_w;
  std::unique_ptr<dds::ControlReader<msg::StepDone>> done_r;
  std::unique_ptr<dds::ControlReader<msg::FederateReport>> report_r;
  std::unique_ptr<dds::ControlReader<msg::RunCommand>> command_r;
  Spawner spawner;

  std::map<std::string, msg::FederateHello> hellos;  // latest per name
  std::map<std::string, Member> members;             // in the barrier
  std::map<std::string, std::uint32_t> incarnations;  // last incarnation given per name
  std::uint32_t roster_version = 0;
  std::set<std::string> pending_join;  // configured hellos waiting for roster match

  std::mutex lost_mutex;
  std::map<std::string, std::string> done_writer_names;  // publication handle -> name
  std::set<std::string> lost;                           // names whose done writer went away

  // The express lane (docs/protocol.md "Threads of the orchestrator"): in an afap run with nothing
  // for the main loop to decide, the grant of step k+1 is written from the DDS receive thread
  // the moment the last done of step k arrives, instead of after the main loop has woken up. It
  // keeps its own copy of the members (with the counts of their dones) so that the grant is the
  // one the main loop would have written; the main loop still reads every done.
  struct Express {
    std::mutex mutex;
    bool armed = false;
    std::uint64_t step = 0;             // the step whose dones it is collecting
    std::set<std::string> waiting;      // members still to report for that step
    std::map<std::string, Member> members;
    std::uint64_t sent_step = 0;        // the last grant it wrote (0: none; it never grants 0)
    std::uint64_t grants = 0;           // how many it wrote (summary.json: express_grants)
  } express;
  const std::atomic<int>* run_signal = nullptr;
  std::deque<msg::StepDone> early_dones;  // main loop: dones of a step after the one it reads

  msg::RunState state;
  std::vector<msg::RunCommand> pending_commands;
  std::uint64_t last_command_id = 0;
  bool stop_requested = false;
  bool paused = false;

  static std::string handle_key(const eprosima::fastrtps::rtps::InstanceHandle_t& h) {
    std::string s;
    for (int i = 0; i < 16; ++i) s += static_cast<char>(h.value[i]);
    return s;
  }

  void publish_state(msg::RunPhase phase, std::uint64_t step, const std::string& reason) {
    state.run_id(run_id);
    state.phase(phase);
    state.step(step);
    state.t_ns(static_cast<std::int64_t>(step) * fed.step_ns);
    state.reason(reason.substr(0, 511));
    state.last_command_id(last_command_id);
    state_w->write(state);
  }

  void create_endpoints() {
    dds::ParticipantOptions po{fed.domain, fed.profile, opt.interface_address, opt.peers,
                               "orchestrator"};
    participant = std::make_unique<dds::Participant>(po);
    auto& p = *participant;
    hello_r = std::make_unique<dds::ControlReader<msg::FederateHello>>(p, dds::control::kHello,
                                                                       QosClass::kDurableLatest);
    scenario_w = std::make_unique<dds::ControlWriter<msg::ScenarioDistribution>>(
        p, dds::control::kScenario, QosClass::kDurableLatest);
    roster_w = std::make_unique<dds::ControlWriter<msg::Roster>>(p, dds::control::kRoster,
                                                                 QosClass::kDurableLatest);
    state_w = std::make_unique<dds::ControlWriter<msg::RunState>>(p, dds::control::kRunState,
                                                                  QosClass::kDurableLatest);
    grant_w = std::make_unique<dds::ControlWriter<msg::StepGrant>>(p, dds::control::kGrant,
                                                                   QosClass::kStream);
    done_r = std::make_unique<dds::ControlReader<msg::StepDone>>(
        p, dds::control::kDone, QosClass::kStream,
        [this](const msg::StepDone& d, const eprosima::fastdds::dds::SampleInfo& info) {
          std::lock_guard lock(lost_mutex);
          done_writer_names[handle_key(info.publication_handle)] = d.name().to_string();
        },
        [this](const eprosima::fastdds::dds::SubscriptionMatchedStatus& st) {
          if (st.current_count_change >= 0) return;
          std::lock_guard lock(lost_mutex);
          auto it = done_writer_names.find(handle_key(st.last_publication_handle));
          if (it != done_writer_names.end()) lost.insert(it->second);
        });
    done_r->set_handler([this](const msg::StepDone& d) {
      express_on_done(d);
      return false;  // the main loop reads every done
    });
    report_r = std::make_unique<dds::ControlReader<msg::FederateReport>>(
        p, dds::control::kReport, QosClass::kDurableLatest);
    command_r = std::make_unique<dds::ControlReader<msg::RunCommand>>(p, dds::control::kCommand,
                                                                      QosClass::kStream);
  }

  void distribute_scenario() {
    msg::ScenarioDistribution sd;
    sd.run_id(run_id);
    sd.seed(fed.seed);
    sd.scenario_name(bundle.scenario_name);
    sd.scenario_yaml(bundle.scenario_yaml);
    sd.realtime(fed.pacing == core::Pacing::kRealtime);
    sd.speed(fed.speed);
    for (const auto& f : bundle.files) {
      msg::ScenarioFile sf;
      sf.path(f.path);
      sf.content(f.content);
      sd.files().push_back(sf);
    }
    scenario_w->write(sd);
  }

  void spawn_local() {
    std::filesystem::create_directories(opt.run_dir + "/logs");
    for (const auto& f : fed.federates) {
      if (f.host != "local") continue;
      std::vector<std::string> argv{opt.bin_dir + "/" + dds::federate_executable(f.type),
                                    "--name",     f.name,
                                    "--domain",   std::to_string(fed.domain),
                                    "--profile",  fed.profile,
                                    "--run-dir",  opt.run_dir};
      if (!opt.interface_address.empty()) {
        argv.push_back("--interface");
        argv.push_back(opt.interface_address);
      }
      for (const auto& peer : opt.peers) {
        argv.push_back("--peer");
        argv.push_back(peer);
      }
      for (const auto& a : f.args) argv.push_back(a);
      spawner.spawn(f.name, argv, opt.run_dir + "/logs/" + core::federate_file_name(f.name) + ".out");
      log->debug("spawned {}", f.name);
    }
  }

  // Takes new hellos; returns a configuration error text of a federate, if any.
  std::string absorb_hellos() {
    std::string error;
    for (auto& h : hello_r->take_all()) {
      const std::string name = h.name().to_string();
      if (!fed.find(name)) {
        log->warn("ignoring hello from '{}': not a federate of this scenario", name);
        continue;
      }
      if (!h.error().to_string().empty()) error = name + ": " + h.error().to_string();
      hellos[name] = h;
    }
    return error;
  }

  bool is_member_token(const std::string& name, std::uint64_t token) const {
    auto it = members.find(name);
    return it != members.end() && it->second.token == token;
  }

  void publish_roster(const std::vector<std::string>& names) {
    msg::Roster roster;
    roster.run_id(run_id);
    roster.version(++roster_version);
    for (const auto& n : names) {
      const auto& h = hellos.at(n);
      msg::RosterEntry e;
      e.name(n);
      e.token(h.token());
      for (const auto& t : h.inputs()) e.inputs().push_back(t);
      for (const auto& t : h.outputs()) e.outputs().push_back(t);
      roster.entries().push_back(e);
    }
    roster_w->write(roster);
  }

  std::string check_children() {
    std::string reason;
    for (const auto& c : spawner.poll()) {
      auto& fr = result.federates[c.name];
      fr.name = c.name;
      fr.exit_status = c.status;
      log->warn("{} exited with status {}", c.name, c.status);
      if (reason.empty()) reason = c.name + " exited with status " + std::to_string(c.status);
      std::lock_guard lock(lost_mutex);
      lost.insert(c.name);
    }
    return reason;
  }

  void absorb_commands() {
    for (auto& c : command_r->take_all()) {
      const std::string cmd = c.command().to_string();
      last_command_id = std::max(last_command_id, c.id());
      result.commands.push_back(cmd + (c.target().to_string().empty() ? "" : " " + c.target().to_string()) +
                                (c.arguments().to_string().empty() ? "" : " " + c.arguments().to_string()));
      log->info("operator command: {} {} {}", cmd, c.target().to_string(), c.arguments().to_string());
      if (cmd == "pause") {
        paused = true;
      } else if (cmd == "resume") {
        paused = false;
      } else if (cmd == "stop") {
        stop_requested = true;
      } else if (pending_commands.size() < 8) {
        pending_commands.push_back(c);
      }
      publish_state(paused ? msg::PHASE_PAUSED : msg::PHASE_RUNNING, state.step(), "");
    }
  }

  // Members that must report for `step` (all whose period divides it; at the drain step those
  // that want it).
  static std::set<std::string> scheduled(const std::map<std::string, Member>& ms,
                                         std::uint64_t step, bool final_step) {
    std::set<std::string> out;
    for (const auto& [n, m] : ms)
      if (final_step ? m.wants_final : step % static_cast<std::uint64_t>(m.period) == 0)
        out.insert(n);
    return out;
  }

  void write_grant(const std::map<std::string, Member>& ms, std::uint64_t step, bool final_step,
                   const std::vector<msg::RunCommand>& commands) {
    msg::StepGrant g;
    g.run_id(run_id);
    g.step(step);
    g.t_ns(static_cast<std::int64_t>(step) * fed.step_ns);
    g.final_step(final_step);
    for (const auto& [n, m] : ms) {
      msg::Member mm;
      mm.name(n);
      mm.token(m.token);
      mm.incarnation(m.incarnation);
      g.members().push_back(mm);
      for (const auto& [topic, count] : m.counts) {
        msg::WriterCount wc;
        wc.topic(topic);
        wc.source(n);
        wc.incarnation(m.incarnation);
        wc.count(count);
        g.counts().push_back(wc);
      }
    }
    for (const auto& c : commands) g.commands().push_back(c);
    grant_w->write(g);
  }

  // Lets the express lane write the grant after `step` if nothing intervenes (called by the
  // main loop just before it writes the grant of `step`).
  void arm_express(std::uint64_t step) {
    std::lock_guard lock(express.mutex);
    express.armed = fed.pacing == core::Pacing::kAfap && !paused && !stop_requested &&
                    pending_join.empty();
    express.step = step;
    express.members = members;
    express.waiting = scheduled(members, step, false);
    express.sent_step = 0;
  }
  void disarm_express() {
    std::lock_guard lock(express.mutex);
    express.armed = false;
  }
  // Whether the express lane wrote the grant of `step`.
  bool express_sent(std::uint64_t step) {
    std::lock_guard lock(express.mutex);
    return express.sent_step != 0 && express.sent_step >= step;  // it may be steps ahead
  }

  // In the done reader's listener, before the done is queued for the main loop.
  void express_on_done(const msg::StepDone& d) {
    std::lock_guard lock(express.mutex);
    if (!express.armed || d.step() != express.step) return;
    const std::string n = d.name().to_string();
    auto it = express.members.find(n);
    if (!express.waiting.count(n) || it == express.members.end() || it->second.token != d.token())
      return;
    for (const auto& wc : d.counts()) it->second.counts[wc.topic().to_string()] = wc.count();
    express.waiting.erase(n);
    // Anything the main loop must decide on stops the lane: it then grants the next step itself.
    if (!d.end_request().to_string().empty()) express.armed = false;
    if (!express.waiting.empty() || !express.armed) return;
    const std::uint64_t next = express.step + 1;
    // The last step is left to the main loop (the drain follows it).
    bool clear = next < result.steps_total && !(run_signal && *run_signal) && command_r &&
                 command_r->empty() && hello_r && hello_r->empty();
    if (clear) {
      std::lock_guard lost_lock(lost_mutex);
      for (const auto& l : lost) clear = clear && !express.members.count(l);
    }
    if (!clear) {
      express.armed = false;
      return;
    }
    write_grant(express.members, next, false, {});
    ++express.grants;
    express.sent_step = next;
    express.step = next;
    express.waiting = scheduled(express.members, next, false);
  }

  // Drops `name` from the barrier (continue policy).
  void drop(const std::string& name, std::uint64_t step, const std::string& why) {
    members.erase(name);
    auto& fr = result.federates[name];
    fr.dropped_at_steps.push_back(step);
    log->warn("dropped {} at step {}: {}", name, step, why);
  }

  RunResult run(std::atomic<int>& signal, const ProgressFn& progress);
  bool wait_ready(std::atomic<int>& signal, std::string* reason);
  void admit_rejoiners(std::uint64_t step);
  void collect_reports();
};

Orchestrator::Orchestrator(core::FederationConfig federation, core::ScenarioBundle bundle,
                           RunOptions options, std::shared_ptr<spdlog::logger> log)
    : impl_(std::make_unique<Impl>()) {
  impl_->fed = std::move(federation);
  impl_->bundle = std::move(bundle);
  impl_->opt = std::move(options);
  impl_->log = std::move(log);
}

Orchestrator::~Orchestrator() = default;

RunResult Orchestrator::run(std::atomic<int>& signal, const ProgressFn& progress) {
  return impl_->run(signal, progress);
}

bool Orchestrator::Impl::wait_ready(std::atomic<int>& signal, std::string* reason) {
  const auto deadline = Clock::now() + std::chrono::nanoseconds(fed.join_timeout_ns);
  std::vector<std::string> required;
  for (const auto& f : fed.federates)
    if (f.required) required.push_back(f.name);
  // 1. Every required federate configured.
  for (;;) {
    if (signal) return *reason = "interrupted while waiting for federates", false;
    std::string err = absorb_hellos();
    if (!err.empty()) return *reason = "configuration failed: " + err, false;
    std::string died = check_children();
    if (!died.empty()) return *reason = died + " before the run started", false;
    std::vector<std::string> missing;
    for (const auto& n : required)
      if (!hellos.count(n) || !hellos[n].configured()) missing.push_back(n);
    if (missing.empty()) break;
    if (Clock::now() > deadline) {
      std::string list;
      for (const auto& n : missing) list += (list.empty() ? "" : ", ") + n;
      return *reason = "federates did not join within the join timeout: " + list, false;
    }
    std::unique_lock lock(hello_r->mutex());
    hello_r->cv().wait_for(lock, 20ms);
  }
  // 2. Roster of every configured federate; wait until each matched its endpoints.
  std::vector<std::string> names;
  for (const auto& [n, h] : hellos)
    if (h.configured()) names.push_back(n);
  publish_roster(names);
  publish_state(msg::PHASE_INITIALIZING, 0, "");
  for (;;) {
    if (signal) return *reason = "interrupted while initializing", false;
    absorb_hellos();
    std::string died = check_children();
    if (!died.empty()) return *reason = died + " before the run started", false;
    eprosima::fastdds::dds::PublicationMatchedStatus gst;
    grant_w->get()->get_publication_matched_status(gst);
    bool ready = gst.current_count >= static_cast<int>(names.size()) &&
                 done_r->matched() >= static_cast<int>(names.size());
    for (const auto& n : names) ready = ready && hellos[n].roster_version() == roster_version;
    if (ready) break;
    if (Clock::now() > deadline)
      return *reason = "federates did not match their DDS endpoints within the join timeout", false;
    std::unique_lock lock(hello_r->mutex());
    hello_r->cv().wait_for(lock, 20ms);
  }
  for (const auto& n : names) {
    const auto* entry = fed.find(n);
    Member m;
    m.name = n;
    m.token = hellos[n].token();
    m.incarnation = ++incarnations[n];
    m.period = entry->period;
    m.wants_final = hellos[n].wants_final_step();
    members[n] = m;
    auto& fr = result.federates[n];
    fr.name = n;
    fr.incarnations = m.incarnation;
  }
  return true;
}

void Orchestrator::Impl::admit_rejoiners(std::uint64_t step) {
  absorb_hellos();
  // A configured hello with a new token from a federate not in the barrier: roster, then admit.
  bool new_pending = false;
  for (const auto& [n, h] : hellos) {
    if (members.count(n) || !h.configured() || pending_join.count(n)) continue;
    if (result.federates.count(n) && !result.federates[n].dropped_at_steps.empty() &&
        fed.on_federate_loss == core::LossPolicy::kAbort)
      continue;
    pending_join.insert(n);
    new_pending = true;
  }
  if (new_pending) {
    std::vector<std::string> names;
    for (const auto& [n, m] : members) names.push_back(n);
    for (const auto& n : pending_join) names.push_back(n);
    publish_roster(names);
  }
  for (auto it = pending_join.begin(); it != pending_join.end();) {
    const auto& h = hellos[*it];
    const auto* entry = fed.find(*it);
    if (h.roster_version() == roster_version && step % static_cast<std::uint64_t>(entry->period) == 0) {
      Member m;
      m.name = *it;
      m.token = h.token();
      m.incarnation = ++incarnations[*it];
      m.period = entry->period;
      m.wants_final = h.wants_final_step();
      members[*it] = m;
      {
        std::lock_guard lock(lost_mutex);
        lost.erase(*it);
      }
      auto& fr = result.federates[*it];
      fr.name = *it;
      fr.incarnations = m.incarnation;
      fr.rejoined_at_steps.push_back(step);
      log->info("{} rejoins at step {} as incarnation {}", *it, step, m.incarnation);
      it = pending_join.erase(it);
    } else {
      ++it;
    }
  }
}

void Orchestrator::Impl::collect_reports() {
  std::set<std::string> waiting;
  for (const auto& [n, m] : members) waiting.insert(n);
  const auto deadline = Clock::now() + 10s;
  while (!waiting.empty() && Clock::now() < deadline) {
    auto r = report_r->next(50ms);
    check_children();
    if (!r) {
      // A member whose process is gone will not report.
      std::lock_guard lock(lost_mutex);
      for (const auto& n : lost) waiting.erase(n);
      continue;
    }
    const std::string n = r->name().to_string();
    auto m = members.find(n);
    if (m == members.end() || m->second.token != r->token()) continue;
    auto& fr = result.federates[n];
    fr.reported = true;
    fr.digest = r->digest();
    fr.samples = r->samples_published();
    fr.steps = r->steps_done();
    fr.ok = r->ok();
    fr.error = r->error().to_string();
    fr.stats_json = r->stats_json().to_string();
    waiting.erase(n);
  }
  for (const auto& n : waiting) log->warn("no final report from {}", n);
}

RunResult Orchestrator::Impl::run(std::atomic<int>& signal, const ProgressFn& progress) {
  const auto wall_start = Clock::now();
  run_id = make_run_id(fed.name);
  result = RunResult::begin(fed, "processes");
  result.run_id = run_id;
  auto finish = [&](const std::string& outcome, const std::string& reason, std::uint64_t step) {
    result.outcome = outcome;
    result.reason = reason;
    result.steps_completed = step;
    result.sim_time_s = core::to_seconds(static_cast<std::int64_t>(step) * fed.step_ns);
    publish_state(outcome == "aborted" ? msg::PHASE_ABORTED : msg::PHASE_FINISHED, step, reason);
    collect_reports();
    state_w->wait_acked(2s);
    if (opt.spawn_local) spawner.reap_all(15s);
    for (const auto& c : spawner.children()) {
      result.federates[c.name].exit_status = c.status;
      result.federates[c.name].max_rss_kb = c.max_rss_kb;
    }
    struct rusage self {};
    ::getrusage(RUSAGE_SELF, &self);
    result.max_rss_kb = self.ru_maxrss;
    result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    return result;
  };

  try {
    create_endpoints();
  } catch (const std::exception& e) {
    result.reason = e.what();
    return result;
  }
  publish_state(msg::PHASE_WAITING, 0, "");
  distribute_scenario();
  if (opt.spawn_local) {
    try {
      spawn_local();
    } catch (const std::exception& e) {
      return finish("aborted", e.what(), 0);
    }
  }
  std::string reason;
  if (!wait_ready(signal, &reason)) {
    log->error("{}", reason);
    return finish("aborted", reason, 0);
  }

  const std::uint64_t total = result.steps_total;
  publish_state(msg::PHASE_RUNNING, 0, "");
  log->info("running {} steps of {} ({} federates)", total, core::format_duration(fed.step_ns),
            members.size());
  auto pace_anchor_wall = Clock::now();
  std::int64_t pace_anchor_t = 0;
  auto last_progress = Clock::now();
  const auto run_wall_start = Clock::now();
  std::uint64_t k = 0;
  std::string stop_reason;
  std::string end_request;  // first federate's request to end the run ("name: why")
  bool aborted = false;

  auto wait_dones = [&](std::uint64_t step, bool final_step) -> bool {
    std::set<std::string> waiting = scheduled(members, step, final_step);
    auto deadline = Clock::now() + std::chrono::nanoseconds(fed.step_deadline_ns);
    // Dones of this step that came in while the previous one was still being read (the express
    // lane had already granted this step).
    std::deque<msg::StepDone> pending;
    pending.swap(early_dones);
    while (!waiting.empty()) {
      // One wake-up when all the awaited dones are in (or at 50 ms to look for lost federates).
      std::deque<msg::StepDone> dones;
      if (!pending.empty())
        dones.swap(pending);
      else
        dones = done_r->take_at_least(
            waiting.size(), std::chrono::duration_cast<std::chrono::nanoseconds>(
                                std::min<Clock::duration>(deadline - Clock::now(), 50ms)));
      for (const auto& d : dones) {
        if (d.step() > step && !final_step) {
          early_dones.push_back(d);  // of a step the express lane granted already
          continue;
        }
        const std::string n = d.name().to_string();
        if (d.step() == step && waiting.count(n) && is_member_token(n, d.token())) {
          auto& m = members[n];
          for (const auto& wc : d.counts()) m.counts[wc.topic().to_string()] = wc.count();
          if (d.status_changed()) m.status = d.status().to_string();
          if (!d.notice().to_string().empty()) {
            log->info("{}: {}", n, d.notice().to_string());
          }
          if (!d.end_request().to_string().empty() && end_request.empty())
            end_request = n + ": " + d.end_request().to_string();
          waiting.erase(n);
        }
      }
      if (!dones.empty() && (waiting.empty() || Clock::now() < deadline)) continue;
      if (signal && !stop_requested) {
        stop_requested = true;
        log->warn("interrupted: stopping after this step");
      }
      std::string died = check_children();
      std::set<std::string> gone;
      {
        std::lock_guard lock(lost_mutex);
        for (const auto& n : lost)
          if (members.count(n)) gone.insert(n);
      }
      const bool late = Clock::now() >= deadline;
      if (late)
        for (const auto& n : waiting) gone.insert(n);
      if (gone.empty()) continue;
      // A late done must not let the express lane grant the next step with a member that is
      // being dropped (or in a run that is aborting).
      disarm_express();
      for (const auto& n : gone) {
        const std::string why = late && waiting.count(n)
                                    ? "missed the step deadline (" +
                                          core::format_duration(fed.step_deadline_ns) + ") at step " +
                                          std::to_string(step)
                                    : "lost (process or DDS participant gone) at step " +
                                          std::to_string(step);
        if (fed.on_federate_loss == core::LossPolicy::kAbort) {
          stop_reason = n + " " + why;
          aborted = true;
          spawner.kill(n, SIGKILL);
          return false;
        }
        drop(n, step, why);
        waiting.erase(n);
      }
      deadline = Clock::now() + std::chrono::nanoseconds(fed.step_deadline_ns);
    }
    return true;
  };

  auto grant = [&](std::uint64_t step, bool final_step) {
    write_grant(members, step, final_step, pending_commands);
    pending_commands.clear();
  };

  // After the dones of step k: count it, end the run on a federate's request, show progress.
  auto step_completed = [&]() -> bool {
    ++k;
    result.steps_completed = k;
    if (!end_request.empty()) {
      stop_reason = end_request;
      log->info("{} asked to end the run after step {}", end_request, k - 1);
      return false;
    }
    if (progress && Clock::now() - last_progress > 500ms) {
      last_progress = Clock::now();
      std::map<std::string, std::string> statuses;
      for (const auto& [n, m] : members) statuses[n] = m.status;
      progress(progress_line(static_cast<std::int64_t>(k) * fed.step_ns, fed.duration_ns,
                             std::chrono::duration<double>(Clock::now() - run_wall_start).count(),
                             paused ? "paused" : "running", statuses));
    }
    return true;
  };

  run_signal = &signal;
  while (k < total) {
    if (express_sent(k)) {
      // Granted by the express lane the moment step k-1 completed: nothing to decide between
      // the steps (it stops itself on a signal, a command, a hello, a loss or an end request).
      if (!wait_dones(k, false) || !step_completed()) break;
      continue;
    }
    if (signal && !stop_requested) {
      stop_requested = true;
      log->warn("interrupted (signal {}): stopping cleanly", signal.load());
    }
    absorb_commands();
    if (stop_requested) {
      stop_reason = signal ? "interrupted by signal" : "stopped by operator";
      break;
    }
    if (paused) {
      publish_state(msg::PHASE_PAUSED, k, "paused by operator");
      while (paused && !stop_requested && !signal) {
        {
          std::unique_lock lock(command_r->mutex());
          command_r->cv().wait_for(lock, 100ms);
        }
        check_children();
        absorb_commands();
      }
      pace_anchor_wall = Clock::now();
      pace_anchor_t = static_cast<std::int64_t>(k) * fed.step_ns;
      publish_state(msg::PHASE_RUNNING, k, "");
      continue;
    }
    admit_rejoiners(k);
    if (members.empty()) {
      stop_reason = "no federate left in the federation";
      aborted = true;
      break;
    }
    if (fed.pacing == core::Pacing::kRealtime) {
      const auto target = pace_anchor_wall + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                                 (static_cast<std::int64_t>(k) * fed.step_ns - pace_anchor_t) / fed.speed));
      const auto now = Clock::now();
      if (now < target) {
        std::this_thread::sleep_until(target);
      } else {
        const double late_ms = std::chrono::duration<double, std::milli>(now - target).count();
        if (late_ms > core::to_seconds(fed.step_ns) * 1e3) {
          ++result.overruns;
          result.max_late_ms = std::max(result.max_late_ms, late_ms);
        }
      }
    }
    arm_express(k);
    grant(k, false);
    if (!wait_dones(k, false) || !step_completed()) break;
  }
  disarm_express();
  {
    std::lock_guard lock(express.mutex);
    result.express_grants = express.grants;
  }
  result.running_wall_s = std::chrono::duration<double>(Clock::now() - run_wall_start).count();
  if (aborted) {
    log->error("run aborted at step {}: {}", k, stop_reason);
    return finish("aborted", stop_reason, k);
  }
  // Drain step: recorders take what the last step published.
  publish_state(msg::PHASE_STOPPING, k, stop_reason);
  grant(k, true);
  if (!wait_dones(k, true)) return finish("aborted", stop_reason, k);
  const std::string outcome =
      k == total ? "finished" : (!end_request.empty() ? "completed" : "stopped");
  log->info("run {} at step {} ({})", outcome, k, stop_reason.empty() ? "end of scenario" : stop_reason);
  return finish(outcome, stop_reason, k);
}

}  // namespace skyfed::orchestrator
