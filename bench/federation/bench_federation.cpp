// Federation benchmark (issue 2): raw Fast DDS round trip between two processes on this
// machine, then the orchestrated step time with 1, 3 and 6 federates in two traffic patterns —
// (a) each publishes a state sample per step read by the recorder and one other federate,
// (b) all-to-all 128-byte samples — as separate processes and in-process, with peak memory.
// Usage: bench_federation [--steps N] [--pings N]. Prints a markdown table (docs/benchmarks.md).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>

#include "dds/endpoints.h"

namespace fs = std::filesystem;
using namespace skyfed;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kPingDomain = 190;

std::string exe_dir() { return fs::read_symlink("/proc/self/exe").parent_path().string(); }

// Echo side of the round trip: reads "ping" blobs and writes them back on "pong" from the DDS
// receive thread, as a federate runs its step from the grant's receive thread (protocol.cpp).
int pong(int count) {
  skyfed::dds::Participant p(skyfed::dds::ParticipantOptions{kPingDomain, "local", "", {}, "pong"});
  skyfed::dds::ControlWriter<skyfed::msg::BlobSample> out(p, "bench.pong", skyfed::dds::QosClass::kStream);
  skyfed::dds::ControlReader<skyfed::msg::BlobSample> in(p, "bench.ping", skyfed::dds::QosClass::kStream);
  std::atomic<int> echoed{0};
  in.set_handler([&](const skyfed::msg::BlobSample& s) {
    skyfed::msg::BlobSample copy = s;
    out.write(copy);
    if (++echoed == count) in.poke();
    return true;
  });
  // Ends when all are echoed, or after 20 s without a ping.
  int seen = 0;
  for (auto last = Clock::now(); echoed < count && Clock::now() - last < std::chrono::seconds(20);) {
    in.next(std::chrono::seconds(1));
    if (echoed != seen) seen = echoed, last = Clock::now();
  }
  in.set_handler({});
  out.wait_acked(std::chrono::seconds(2));
  return echoed == count ? 0 : 1;
}

double raw_round_trip_us(int pings) {
  pid_t child = ::fork();
  if (child == 0) {
    const std::string self = exe_dir() + "/bench_federation";
    const std::string n = std::to_string(pings + 50);
    ::execl(self.c_str(), self.c_str(), "--pong", n.c_str(), nullptr);
    ::_exit(127);
  }
  std::vector<double> rtt;
  {
    skyfed::dds::Participant p(skyfed::dds::ParticipantOptions{kPingDomain, "local", "", {}, "ping"});
    skyfed::dds::ControlWriter<skyfed::msg::BlobSample> out(p, "bench.ping", skyfed::dds::QosClass::kStream);
    skyfed::dds::ControlReader<skyfed::msg::BlobSample> in(p, "bench.pong", skyfed::dds::QosClass::kStream);
    // Wait for both directions to match (bounded).
    const auto deadline = Clock::now() + std::chrono::seconds(20);
    eprosima::fastdds::dds::PublicationMatchedStatus st;
    while (Clock::now() < deadline) {
      out.get()->get_publication_matched_status(st);
      if (st.current_count > 0 && in.matched() > 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    skyfed::msg::BlobSample s;
    s.key("bench");
    for (int i = 0; i < pings + 50; ++i) {
      const auto t0 = Clock::now();
      out.write(s);
      if (!in.next(std::chrono::seconds(5))) break;
      if (i >= 50) rtt.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  if (rtt.empty()) return -1;
  std::sort(rtt.begin(), rtt.end());
  return rtt[rtt.size() / 2];
}

std::string scenario(const std::string& pattern, int n, int domain, int steps) {
  std::ostringstream s;
  s << "name: bench-" << pattern << n << "\nseed: 1\nfederation:\n  domain: " << domain
    << "\n  step: 10ms\n  duration: " << steps * 10 << "ms\n  pacing: afap\n  join_timeout: 60s\n"
    << "federates:\n";
  const std::string type = pattern == "a" ? "counter" : "blob";
  for (int i = 0; i < n; ++i) s << "  " << type << "/f" << i << ": {period: 1}\n";
  if (pattern == "a") s << "  recorder: {period: 1}\n";
  if (pattern == "a" && n > 1) {
    s << "testing:\n";
    for (int i = 0; i < n; ++i) s << "  counter/f" << i << ": {reads: [counter/f" << (i + 1) % n << "]}\n";
  }
  return s.str();
}

struct Result {
  double step_us = -1;
  std::string digest;
  long orchestrator_kb = 0;
  long max_federate_kb = 0;
};

Result run(const std::string& yaml, const std::string& dir, bool in_process) {
  fs::create_directories(dir);
  std::ofstream(dir + "/s.yaml") << yaml;
  std::string cmd = exe_dir() + "/skyfed run " + dir + "/s.yaml --out " + dir + "/run --quiet" +
                    (in_process ? " --in-process" : "") + " > " + dir + "/log 2>&1";
  Result r;
  if (std::system(cmd.c_str()) != 0) return r;
  std::ifstream in(dir + "/run/summary.json");
  auto j = nlohmann::json::parse(in);
  r.step_us = j["step_wall_us"];
  r.digest = j["digest"];
  r.orchestrator_kb = j["max_rss_kb"];
  for (auto& [name, f] : j["federates"].items())
    if (f.contains("max_rss_kb")) r.max_federate_kb = std::max<long>(r.max_federate_kb, f["max_rss_kb"]);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 2000, pings = 2000;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--pong") && i + 1 < argc) return pong(std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--steps") && i + 1 < argc) steps = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--pings") && i + 1 < argc) pings = std::atoi(argv[++i]);
  }
  const double rtt = raw_round_trip_us(pings);
  std::printf("raw Fast DDS round trip (two processes, shared memory + loopback, median of %d): %.1f us\n\n",
              pings, rtt);
  std::printf("| pattern | federates | processes: us/step | x raw RTT | in-process: us/step | speed-up | digests equal | peak RSS orchestrator / largest federate |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  const std::string base = (fs::temp_directory_path() / ("skyfed-bench-" + std::to_string(::getpid()))).string();
  int domain = 191;
  for (const std::string pattern : {"a", "b"}) {
    for (int n : {1, 3, 6}) {
      const std::string yaml = scenario(pattern, n, domain++, steps);
      const std::string dir = base + "/" + pattern + std::to_string(n);
      Result proc = run(yaml, dir + "/p", false);
      Result inproc = run(yaml, dir + "/i", true);
      std::printf("| (%s) | %d | %.0f | %.2f | %.1f | %.0fx | %s | %ld / %ld MiB |\n", pattern.c_str(), n,
                  proc.step_us, proc.step_us / rtt, inproc.step_us,
                  inproc.step_us > 0 ? proc.step_us / inproc.step_us : 0.0,
                  proc.digest == inproc.digest && !proc.digest.empty() ? "yes" : "NO",
                  proc.orchestrator_kb / 1024, proc.max_federate_kb / 1024);
      std::fflush(stdout);
    }
  }
  fs::remove_all(base);
  return 0;
}
