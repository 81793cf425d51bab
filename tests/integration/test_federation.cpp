// Integration tests of the federation backbone with real processes, each on its own DDS domain
// (issue 2 "What must be shown"): exact outputs of counter federates over several periods,
// completeness under CPU load, determinism (repeat, afap vs realtime, in-process), fault
// policies, orchestrator loss, SIGINT, operator control.
#include <gtest/gtest.h>

#include "harness.h"

using namespace skyfed::testing;
using namespace std::chrono_literals;

namespace {

// Three counters with periods 1, 2 and 5 that read each other, plus the recorder.
std::string counters_scenario(int domain, const std::string& duration, const std::string& pacing,
                              const std::string& extra_testing = "",
                              const std::string& policy = "abort",
                              const std::string& b_host = "local",
                              const std::string& deadline = "10s") {
  return "name: counters\n"
         "seed: 7\n"
         "federation:\n"
         "  domain: " + std::to_string(domain) + "\n"
         "  step: 10ms\n"
         "  duration: " + duration + "\n"
         "  pacing: " + pacing + "\n"
         "  on_federate_loss: " + policy + "\n"
         "  step_deadline: " + deadline + "\n"
         "  join_timeout: 30s\n"
         "federates:\n"
         "  counter/a: {period: 1}\n"
         "  counter/b: {period: 2, host: " + b_host + "}\n"
         "  counter/c: {period: 50ms}\n"
         "  recorder: {period: 1}\n"
         "testing:\n"
         "  counter/a: {reads: [counter/b, counter/c]" + extra_testing + "}\n"
         "  counter/b: {reads: [counter/a, counter/c]}\n"
         "  counter/c: {reads: [counter/a, counter/b]}\n";
}

}  // namespace

TEST(Federation, CountersOverSeveralPeriodsGiveExactOutputs) {
  TempDir dir("counters");
  auto scenario = dir.file("s.yaml", counters_scenario(110, "2s", "afap"));
  const std::string run = dir.path() + "/run";
  ASSERT_EQ(run_skyfed({"run", scenario, "--out", run, "--quiet"}, dir.path() + "/log"), 0)
      << read_text(dir.path() + "/log");
  auto s = summary(run);
  EXPECT_EQ(s["outcome"], "finished");
  EXPECT_EQ(s["steps_completed"], 200);
  // 2 s at 10 ms: a steps 200 times, b (period 2) 100, c (period 5) 40.
  EXPECT_EQ(s["federates"]["counter/a"]["stats"]["own_steps"], 200);
  EXPECT_EQ(s["federates"]["counter/b"]["stats"]["own_steps"], 100);
  EXPECT_EQ(s["federates"]["counter/c"]["stats"]["own_steps"], 40);
  // a consumes at t_k every sample valid by then: b's valid at 2j*dt for j<=99 -> 99 by
  // step 199; c's valid at 5j*dt -> 39. The checks inside the counters assert every value.
  EXPECT_EQ(s["federates"]["counter/a"]["stats"]["received"], 99 + 39);
  for (const char* n : {"counter/a", "counter/b", "counter/c"}) EXPECT_TRUE(s["federates"][n]["ok"]);
  // The recorder has every sample, including those of the last step (drain step).
  const std::string db = run + "/run.sqlite";
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM samples WHERE topic='test.Counter'"), 200 + 100 + 40);
  EXPECT_EQ(query_int(db, "SELECT MAX(json_extract(json,'$.value')) FROM samples WHERE source='counter/c'"), 40);
  EXPECT_EQ(query_int(db, "SELECT MIN(valid_ns) FROM samples WHERE source='counter/b'"), 20'000'000);
}

TEST(Federation, NoSampleMissedOrLateUnderCpuLoad) {
  TempDir dir("load");
  auto scenario = dir.file("s.yaml", counters_scenario(111, "3s", "afap", ", busy_us: 200"));
  // Two busy loops compete for both cores while the federation runs.
  Process load1({"sh", "-c", "while :; do :; done"}, "/dev/null");
  Process load2({"sh", "-c", "while :; do :; done"}, "/dev/null");
  const std::string run = dir.path() + "/run";
  ASSERT_EQ(run_skyfed({"run", scenario, "--out", run, "--quiet"}, dir.path() + "/log", 300s), 0)
      << read_text(dir.path() + "/log");
  auto s = summary(run);
  EXPECT_EQ(s["outcome"], "finished");
  // Each counter throws if any producer sample is missing, repeated, out of order or late.
  for (const char* n : {"counter/a", "counter/b", "counter/c"}) {
    EXPECT_TRUE(s["federates"][n]["ok"]) << n << ": " << s["federates"][n]["error"];
  }
  // b (period 2) last steps at k = 298: a's samples valid at (j+1) dt <= 298 dt -> 298, c's
  // valid at 5(j+1) dt <= 298 dt -> 59.
  EXPECT_EQ(s["federates"]["counter/b"]["stats"]["received"], 298 + 59);
}

TEST(Federation, RepeatedAndRealtimeAndInProcessRunsAreIdentical) {
  TempDir dir("determinism");
  auto afap = dir.file("afap.yaml", counters_scenario(112, "1s", "afap"));
  auto realtime = dir.file("rt.yaml", counters_scenario(113, "1s", "realtime"));
  ASSERT_EQ(run_skyfed({"run", afap, "--out", dir.path() + "/r1", "--quiet"}, dir.path() + "/log"), 0);
  ASSERT_EQ(run_skyfed({"run", afap, "--out", dir.path() + "/r2", "--quiet"}, dir.path() + "/log"), 0);
  ASSERT_EQ(run_skyfed({"run", realtime, "--out", dir.path() + "/r3", "--quiet"}, dir.path() + "/log"), 0);
  ASSERT_EQ(run_skyfed({"run", afap, "--out", dir.path() + "/r4", "--in-process", "--quiet"},
                       dir.path() + "/log"),
            0);
  auto s1 = summary(dir.path() + "/r1"), s2 = summary(dir.path() + "/r2"),
       s3 = summary(dir.path() + "/r3"), s4 = summary(dir.path() + "/r4");
  EXPECT_EQ(s3["pacing"], "realtime");
  // Grants of afap runs mostly come from the express lane, a realtime run's all from the main
  // loop: the equal digests and rows below hold for both.
  EXPECT_GT(s1["express_grants"].get<int>(), 0);
  EXPECT_EQ(s3["express_grants"].get<int>(), 0);
  EXPECT_GE(s3["wall_time_s"].get<double>(), 0.95);  // it really was paced
  EXPECT_EQ(s1["digest"], s2["digest"]);
  EXPECT_EQ(s1["digest"], s3["digest"]);
  EXPECT_EQ(s1["digest"], s4["digest"]);
  for (const char* n : {"counter/a", "counter/b", "counter/c"}) {
    EXPECT_EQ(s1["federates"][n]["digest"], s4["federates"][n]["digest"]) << n;
  }
  const std::string rows =
      "SELECT topic, source, incarnation, seq, step, valid_ns, key, json, cdr FROM samples "
      "ORDER BY id";
  auto rows1 = query(dir.path() + "/r1/run.sqlite", rows);
  ASSERT_EQ(rows1.size(), 100u + 50u + 20u);  // 1 s: a 100, b 50, c 20 samples
  EXPECT_EQ(rows1, query(dir.path() + "/r2/run.sqlite", rows));
  EXPECT_EQ(rows1, query(dir.path() + "/r3/run.sqlite", rows));
  EXPECT_EQ(rows1, query(dir.path() + "/r4/run.sqlite", rows));
  EXPECT_EQ(s1["federates"]["recorder"]["stats"]["rows_digest"],
            s4["federates"]["recorder"]["stats"]["rows_digest"]);
}

// Six federates all-to-all (each reads every other one's 128-byte blob and folds it into what it
// publishes next): with steps in the grant's receive thread (the default), with steps in each
// process's main loop, and in one process. Every blob must arrive (5 x 2999 = 14 995 per
// federate; the last step's are not read by anyone) and the three runs must be bit-identical.
// Before the key-hash lock (federates/dds/types.h), main-loop steps lost a sample now and then:
// runs of this size aborted at the completeness check or differed in digest.
TEST(Federation, AllToAllIsCompleteAndIdenticalWhicheverThreadSteps) {
  TempDir dir("alltoall");
  auto blobs = [](int domain, const std::string& thread) {
    std::string y = "name: alltoall\nseed: 1\nfederation:\n  domain: " + std::to_string(domain) +
                    "\n  step: 10ms\n  duration: 30s\n  pacing: afap\n  join_timeout: 30s\n"
                    "  step_thread: " + thread + "\nfederates:\n";
    for (int i = 0; i < 6; ++i) y += "  blob/f" + std::to_string(i) + ": {period: 1}\n";
    return y;
  };
  auto receive = dir.file("receive.yaml", blobs(152, "receive"));
  auto main_loop = dir.file("main.yaml", blobs(153, "main"));
  ASSERT_EQ(run_skyfed({"run", receive, "--out", dir.path() + "/r", "--quiet"}, dir.path() + "/log"), 0)
      << read_text(dir.path() + "/log");
  ASSERT_EQ(run_skyfed({"run", main_loop, "--out", dir.path() + "/m", "--quiet"}, dir.path() + "/log"), 0)
      << read_text(dir.path() + "/log");
  ASSERT_EQ(run_skyfed({"run", receive, "--out", dir.path() + "/i", "--in-process", "--quiet"},
                       dir.path() + "/log"),
            0);
  auto r = summary(dir.path() + "/r"), m = summary(dir.path() + "/m"), i = summary(dir.path() + "/i");
  for (auto* s : {&r, &m, &i}) {
    EXPECT_EQ((*s)["outcome"], "finished") << (*s)["reason"];
    for (int f = 0; f < 6; ++f) {
      const std::string n = "blob/f" + std::to_string(f);
      EXPECT_EQ((*s)["federates"][n]["stats"]["received"], 5 * 2999) << n;
    }
  }
  EXPECT_EQ(r["digest"], m["digest"]);
  EXPECT_EQ(r["digest"], i["digest"]);
  // The orchestrator's express lane granted steps in both process runs (nothing intervened).
  EXPECT_GT(r["express_grants"].get<int>(), 0);
  EXPECT_GT(m["express_grants"].get<int>(), 0);
}

TEST(Federation, KilledFederateUnderAbortStopsTheRunAndIsNamed) {
  TempDir dir("abort");
  auto scenario = dir.file("s.yaml", counters_scenario(114, "30s", "afap", "", "abort", "local", "3s"));
  // counter/b kills itself (SIGKILL) at step 60.
  std::string text = read_text(scenario);
  text.replace(text.find("  counter/b: {reads: [counter/a, counter/c]}"),
               std::string("  counter/b: {reads: [counter/a, counter/c]}").size(),
               "  counter/b: {reads: [counter/a, counter/c], crash_at_step: 60}");
  dir.file("s.yaml", text);
  const std::string run = dir.path() + "/run";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(run_skyfed({"run", scenario, "--out", run, "--quiet"}, dir.path() + "/log", 60s), 1);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  auto s = summary(run);
  EXPECT_EQ(s["outcome"], "aborted");
  EXPECT_NE(s["reason"].get<std::string>().find("counter/b"), std::string::npos) << s["reason"];
  EXPECT_EQ(s["steps_completed"], 60);
  // Start-up (a few s) plus detection, which is immediate for a child process, and the
  // orderly stop; far below the 30 s of simulated time.
  EXPECT_LT(wall, 25.0);
  // Everything up to the abort is in the database.
  EXPECT_EQ(query_int(run + "/run.sqlite", "SELECT COUNT(*) FROM samples WHERE source='counter/a'"), 60);
}

TEST(Federation, KilledFederateUnderContinueRejoinsAndTheGapIsRecorded) {
  TempDir dir("continue");
  std::string text = counters_scenario(115, "12s", "realtime", ", check: false", "continue",
                                       "remote", "2s");
  // b crashes at step 100 (1 s); a and c must not insist on b's samples.
  text.replace(text.find("  counter/b: {reads: [counter/a, counter/c]}"),
               std::string("  counter/b: {reads: [counter/a, counter/c]}").size(),
               "  counter/b: {reads: [counter/a, counter/c], check: false, crash_at_step: 100}");
  text.replace(text.find("  counter/c: {reads: [counter/a, counter/b]}"),
               std::string("  counter/c: {reads: [counter/a, counter/b]}").size(),
               "  counter/c: {reads: [counter/a, counter/b], check: false}");
  auto scenario = dir.file("s.yaml", text);
  const std::string run = dir.path() + "/run";
  Process orch({bin("skyfed"), "run", scenario, "--out", run, "--quiet"}, dir.path() + "/log");
  std::vector<std::string> b_argv{bin("skyfed-testfed"), "--name", "counter/b", "--domain", "115",
                                  "--run-dir", dir.path() + "/b"};
  Process b1(b_argv, dir.path() + "/b1.log");
  auto st1 = b1.wait(30s);
  ASSERT_TRUE(st1.has_value()) << "counter/b did not crash";
  EXPECT_EQ(*st1, 128 + SIGKILL);
  Process b2(b_argv, dir.path() + "/b2.log");
  auto st = orch.wait(60s);
  ASSERT_TRUE(st.has_value());
  EXPECT_EQ(*st, 0) << read_text(dir.path() + "/log");
  auto s = summary(run);
  EXPECT_EQ(s["outcome"], "finished");
  auto b = s["federates"]["counter/b"];
  ASSERT_EQ(b["dropped_at_steps"].size(), 1u) << s.dump(2);
  EXPECT_EQ(b["dropped_at_steps"][0], 100);
  ASSERT_EQ(b["rejoined_at_steps"].size(), 1u);
  const long long rejoin = b["rejoined_at_steps"][0];
  EXPECT_GT(rejoin, 100);
  EXPECT_LT(rejoin, 1200);
  EXPECT_EQ(b["incarnations"], 2);
  const std::string db = run + "/run.sqlite";
  // Incarnation 1 published steps 0, 2, ..., 98 (50 samples); nothing from b between the
  // crash and the rejoin; incarnation 2 from the rejoin step on.
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM samples WHERE source='counter/b' AND incarnation=1"), 50);
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM samples WHERE source='counter/b' AND step>=100 AND step<" +
                              std::to_string(rejoin)),
            0);
  EXPECT_EQ(query_int(db, "SELECT MIN(step) FROM samples WHERE source='counter/b' AND incarnation=2"), rejoin);
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM samples WHERE source='counter/a'"), 1200);
  EXPECT_TRUE(b2.wait(20s).has_value());
}

TEST(Federation, FederatesExitNonZeroWhenTheOrchestratorIsKilled) {
  TempDir dir("orchlost");
  std::string text = counters_scenario(116, "60s", "realtime", "", "abort", "remote");
  auto scenario = dir.file("s.yaml", text);
  Process orch({bin("skyfed"), "orchestrate", scenario, "--out", dir.path() + "/run", "--quiet"},
               dir.path() + "/log");
  Process b({bin("skyfed-testfed"), "--name", "counter/b", "--domain", "116"}, dir.path() + "/b.log");
  // Wait until the run is under way (the recorder has written steps), then kill -9.
  // (`orchestrate` spawns nothing: a, c and the recorder are started here too.)
  Process a({bin("skyfed-testfed"), "--name", "counter/a", "--domain", "116"}, dir.path() + "/a.log");
  Process c({bin("skyfed-testfed"), "--name", "counter/c", "--domain", "116"}, dir.path() + "/c.log");
  Process r({bin("skyfed-recorder"), "--name", "recorder", "--domain", "116", "--run-dir",
             dir.path() + "/run"},
            dir.path() + "/r.log");
  ASSERT_TRUE(eventually(
      [&] { return query_int(dir.path() + "/run/run.sqlite", "SELECT COUNT(*) FROM steps") > 20; },
      30s))
      << read_text(dir.path() + "/log");
  orch.signal(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  for (Process* p : {&a, &b, &c, &r}) {
    auto st = p->wait(15s);
    ASSERT_TRUE(st.has_value()) << "a federate hangs after the orchestrator died";
    EXPECT_EQ(*st, 3);  // kExitOrchestratorLost
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_LT(secs, 15.0);
  EXPECT_NE(read_text(dir.path() + "/b.log").find("lost the orchestrator"), std::string::npos);
}

TEST(Federation, SigintStopsCleanlyWithEveryStepRecorded) {
  TempDir dir("sigint");
  auto scenario = dir.file("s.yaml", counters_scenario(117, "60s", "realtime"));
  const std::string run = dir.path() + "/run";
  Process orch({bin("skyfed"), "run", scenario, "--out", run, "--quiet"}, dir.path() + "/log");
  ASSERT_TRUE(eventually([&] { return query_int(run + "/run.sqlite", "SELECT COUNT(*) FROM steps") > 100; },
                         30s));
  orch.signal(SIGINT);
  auto st = orch.wait(30s);
  ASSERT_TRUE(st.has_value());
  EXPECT_EQ(*st, 0);
  auto s = summary(run);
  EXPECT_EQ(s["outcome"], "stopped");
  const long long k = s["steps_completed"];
  EXPECT_GT(k, 100);
  const std::string db = run + "/run.sqlite";
  // Steps 0..k-1 recorded plus the drain step k, and every sample a published.
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM steps"), k + 1);
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM samples WHERE source='counter/a'"), k);
  EXPECT_EQ(query_int(db, "SELECT MAX(step) FROM samples WHERE source='counter/a'"), k - 1);
  EXPECT_EQ(query(db, "PRAGMA integrity_check").front(), "ok");
}

TEST(Federation, OperatorPausesResumesAndStopsFromTheCommandLine) {
  TempDir dir("control");
  auto scenario = dir.file("s.yaml", counters_scenario(118, "60s", "realtime"));
  const std::string run = dir.path() + "/run";
  Process orch({bin("skyfed"), "run", scenario, "--out", run, "--quiet"}, dir.path() + "/log");
  ASSERT_TRUE(eventually([&] { return query_int(run + "/run.sqlite", "SELECT COUNT(*) FROM steps") > 20; },
                         30s));
  EXPECT_EQ(run_skyfed({"control", "pause", "--domain", "118"}, dir.path() + "/c.log", 20s), 0)
      << read_text(dir.path() + "/c.log");
  // While paused no step advances: the step granted before the pause may still complete, then
  // the count stays put (two reads 500 ms apart: 50 steps would pass at this pacing).
  const std::string steps = "SELECT COUNT(*) FROM steps";
  const std::string db = run + "/run.sqlite";
  std::this_thread::sleep_for(500ms);
  auto settled = query_int(db, steps);
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(query_int(db, steps), settled);
  EXPECT_EQ(run_skyfed({"control", "resume", "--domain", "118"}, dir.path() + "/c.log", 20s), 0);
  EXPECT_EQ(run_skyfed({"control", "stop", "--domain", "118"}, dir.path() + "/c.log", 20s), 0);
  auto st = orch.wait(30s);
  ASSERT_TRUE(st.has_value());
  EXPECT_EQ(*st, 0);
  auto s = summary(run);
  EXPECT_EQ(s["outcome"], "stopped");
  EXPECT_EQ(s["commands"].size(), 3u);
}

TEST(Federation, ValidateAcceptsGoodAndRejectsBadScenariosWithTheirPlace) {
  TempDir dir("validate");
  auto good = dir.file("good.yaml", counters_scenario(119, "1s", "afap"));
  EXPECT_EQ(run_skyfed({"validate", good}, dir.path() + "/good.log", 30s), 0);
  // A mistake in a federate's own section is found by that federate's configure().
  std::string text = counters_scenario(119, "1s", "afap");
  text.replace(text.find("  counter/c: {reads: [counter/a, counter/b]}"),
               std::string("  counter/c: {reads: [counter/a, counter/b]}").size(),
               "  counter/c: {reads: [counter/a, counter/x]}");
  auto bad = dir.file("bad.yaml", text);
  EXPECT_EQ(run_skyfed({"validate", bad}, dir.path() + "/bad.log", 30s), 2);
  const std::string log = read_text(dir.path() + "/bad.log");
  EXPECT_NE(log.find("bad.yaml:19:"), std::string::npos) << log;
  EXPECT_NE(log.find("testing.counter/c.reads[1]: expected the name of a counter federate"),
            std::string::npos)
      << log;
  // An unknown federate type, and a period that does not divide the duration.
  text = counters_scenario(119, "1s", "afap");
  const std::string rec = "  recorder: {period: 1}";
  text.replace(text.find(rec), rec.size(), "  recordr: {period: 1}");
  auto unknown = dir.file("unknown.yaml", text);
  EXPECT_EQ(run_skyfed({"validate", unknown}, dir.path() + "/unknown.log", 30s), 2);
  EXPECT_NE(read_text(dir.path() + "/unknown.log").find("federates.recordr: expected a federate of a known type"),
            std::string::npos)
      << read_text(dir.path() + "/unknown.log");
  // `run` refuses the same input with the same message and status, before starting anything.
  EXPECT_EQ(run_skyfed({"run", bad, "--out", dir.path() + "/run"}, dir.path() + "/run.log", 30s), 2);
  EXPECT_FALSE(fs::exists(dir.path() + "/run/summary.json"));
}
