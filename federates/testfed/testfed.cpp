// Test federates: counter and blob (see testfed.h). Configuration in the scenario's
// `testing: {<federate name>: {...}}` section.
#include "testfed/testfed.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <map>
#include <sstream>
#include <thread>

#include "dds/registry.h"

namespace skyfed::testfed {
namespace {

struct Faults {
  std::int64_t crash_at_step = -1;
  std::int64_t hang_at_step = -1;
  std::int64_t busy_us = 0;

  void read(const core::ConfigNode& s) {
    crash_at_step = s.get_int("crash_at_step", -1, -1, INT64_MAX);
    hang_at_step = s.get_int("hang_at_step", -1, -1, INT64_MAX);
    busy_us = s.get_int("busy_us", 0, 0, 10'000'000);
  }
  void apply(std::uint64_t step) const {
    if (crash_at_step >= 0 && static_cast<std::int64_t>(step) == crash_at_step) ::kill(::getpid(), SIGKILL);
    if (hang_at_step >= 0 && static_cast<std::int64_t>(step) == hang_at_step)
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    if (busy_us > 0) {
      auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(busy_us);
      volatile std::uint64_t x = 0;
      while (std::chrono::steady_clock::now() < until) x = x + 1;
    }
  }
};

core::ConfigNode section_of(const dds::FederateConfig& cfg, std::vector<std::string> keys) {
  auto testing = cfg.scenario.find("testing");
  if (!testing) return core::ConfigNode::load_string("{}", cfg.scenario.file());
  auto s = testing->find(cfg.name);
  if (!s) return core::ConfigNode::load_string("{}", cfg.scenario.file());
  keys.insert(keys.end(), {"crash_at_step", "hang_at_step", "busy_us"});
  s->allow_only(keys);
  return *s;
}

// Publishes value = number of its own steps; reads other counters as event streams and checks
// that each new sample arrives exactly once, in order, at the first step at which it is valid.
class Counter : public dds::Federate {
 public:
  void configure(const dds::FederateConfig& cfg, dds::Ports& ports) override {
    auto s = section_of(cfg, {"reads", "check"});
    faults_.read(s);
    check_ = s.get_bool("check", true);
    name_ = cfg.name;
    if (auto reads = s.find("reads")) {
      for (const auto& r : reads->items()) {
        const std::string source = r.as_string();
        const auto* entry = cfg.federation.find(source);
        if (!entry || entry->type != "counter")
          r.fail("the name of a counter federate of this scenario");
        sources_[source] = Source{entry->period, 0, 0};
      }
    }
    if (!sources_.empty()) in_ = &ports.events<msg::CounterSample>(dds::topic::kTestCounter);
    out_ = &ports.output<msg::CounterSample>(dds::topic::kTestCounter);
    dt_ = cfg.federation.step_ns;
  }

  void step(dds::StepContext& ctx) override {
    faults_.apply(ctx.step);
    ++own_steps_;
    if (in_) {
      for (const auto& s : in_->take_until(ctx.t_ns)) {
        auto it = sources_.find(s.header().source().to_string());
        if (it == sources_.end()) continue;  // a counter we do not read
        auto& src = it->second;
        if (check_ && s.value() != src.last_value + 1)
          fail(ctx, it->first, "value " + std::to_string(src.last_value + 1), s.value());
        src.last_value = s.value();
        integral_ += static_cast<double>(s.value()) * 1e-3;
        ++received_;
      }
      if (check_) {
        // Exactly floor(k / p) samples of a period-p producer are valid at t_k = k dt.
        for (const auto& [name, src] : sources_) {
          const std::int64_t expected = static_cast<std::int64_t>(ctx.step) / src.period;
          if (src.last_value != expected) fail(ctx, name, "value " + std::to_string(expected), src.last_value);
        }
      }
    }
    msg::CounterSample out;
    out.key(name_);
    out.value(own_steps_);
    out.integral(integral_);
    out_->write(out);
  }

  std::string finish() override {
    std::ostringstream j;
    j << "{\"own_steps\": " << own_steps_ << ", \"received\": " << received_
      << ", \"integral\": " << integral_ << "}";
    return j.str();
  }

 private:
  struct Source {
    std::int64_t period;
    std::int64_t last_value;
    std::int64_t unused;
  };
  [[noreturn]] void fail(const dds::StepContext& ctx, const std::string& source,
                         const std::string& expected, std::int64_t got) {
    throw std::runtime_error("step " + std::to_string(ctx.step) + ": from " + source + " expected " +
                             expected + ", got " + std::to_string(got));
  }
  Faults faults_;
  bool check_ = true;
  std::string name_;
  std::map<std::string, Source> sources_;
  dds::EventInput<msg::CounterSample>* in_ = nullptr;
  dds::Output<msg::CounterSample>* out_ = nullptr;
  std::int64_t dt_ = 0;
  std::int64_t own_steps_ = 0;
  std::int64_t received_ = 0;
  double integral_ = 0;
};

// All-to-all traffic: publishes a 128-byte sample per step whose content depends on what it
// received, and reads every other blob federate.
class Blob : public dds::Federate {
 public:
  void configure(const dds::FederateConfig& cfg, dds::Ports& ports) override {
    auto s = section_of(cfg, {});
    faults_.read(s);
    name_ = cfg.name;
    int others = 0;
    for (const auto& f : cfg.federation.federates) others += f.type == "blob" && f.name != cfg.name;
    if (others > 0) in_ = &ports.events<msg::BlobSample>(dds::topic::kTestBlob);
    out_ = &ports.output<msg::BlobSample>(dds::topic::kTestBlob);
  }
  void step(dds::StepContext& ctx) override {
    faults_.apply(ctx.step);
    if (in_)
      for (const auto& s : in_->take_until(ctx.t_ns)) {
        for (auto b : s.data()) checksum_ = (checksum_ ^ b) * 0x100000001b3ull;
        ++received_;
      }
    msg::BlobSample out;
    out.key(name_);
    auto& d = out.data();
    for (std::size_t i = 0; i < d.size(); ++i)
      d[i] = static_cast<std::uint8_t>((checksum_ >> ((i % 8) * 8)) + ctx.step + i);
    out_->write(out);
  }
  std::string finish() override {
    return "{\"received\": " + std::to_string(received_) + "}";
  }

 private:
  Faults faults_;
  std::string name_;
  dds::EventInput<msg::BlobSample>* in_ = nullptr;
  dds::Output<msg::BlobSample>* out_ = nullptr;
  std::uint64_t checksum_ = 0xcbf29ce484222325ull;
  std::uint64_t received_ = 0;
};

}  // namespace

void register_test_federates() {
  dds::register_federate_type("counter", [] { return std::make_unique<Counter>(); }, "skyfed-testfed");
  dds::register_federate_type("blob", [] { return std::make_unique<Blob>(); }, "skyfed-testfed");
  register_radio_stub_federates();
  register_vehicle_stub();
  register_environment_stub();
  register_telemetry_source();
}

}  // namespace skyfed::testfed
