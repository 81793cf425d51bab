// Scenario federation section: parsing and validation (DESIGN.md "A scenario, sketched").
#include "core/scenario.h"

#include <algorithm>
#include <cctype>
#include <cstdint>

namespace skyfed::core {

const std::vector<std::string>& scenario_sections() {
  static const std::vector<std::string> sections{
      "name",     "description", "seed",     "federation", "federates", "vehicles",
      "environment", "guidance", "link",     "telemetry",  "ground",    "recorder",
      "testing"};
  return sections;
}

std::string federate_file_name(std::string name) {
  for (auto& c : name)
    if (c == '/') c = '_';
  return name;
}

const FederateEntry* FederationConfig::find(const std::string& n) const {
  for (const auto& f : federates)
    if (f.name == n) return &f;
  return nullptr;
}

namespace {

bool valid_name(const std::string& s) {
  if (s.empty() || s.size() > 63) return false;
  int slashes = 0;
  for (char c : s) {
    if (c == '/') {
      ++slashes;
      continue;
    }
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      return false;
  }
  return slashes <= 1 && s.front() != '/' && s.back() != '/';
}

}  // namespace

FederationConfig parse_federation(const ConfigNode& root) {
  root.allow_only(scenario_sections());
  FederationConfig cfg;
  cfg.name = root.at("name").as_string();
  if (!valid_name(cfg.name) || cfg.name.find('/') != std::string::npos)
    root.at("name").fail("a name of letters, digits, '-', '_' or '.' (at most 63 characters)");
  cfg.seed = static_cast<std::uint64_t>(root.get_int("seed", 0, 0, INT64_MAX));

  auto fed = root.at("federation");
  fed.allow_only({"domain", "step", "duration", "pacing", "speed", "on_federate_loss", "profile",
                  "step_deadline", "join_timeout", "step_thread"});
  cfg.domain = static_cast<int>(fed.at("domain").as_int(0, 232));
  cfg.step_ns = fed.at("step").as_duration(kNsPerUs, 10 * kNsPerS);
  cfg.duration_ns = fed.at("duration").as_duration(cfg.step_ns, 1000LL * 3600 * kNsPerS);
  if (cfg.duration_ns % cfg.step_ns != 0)
    fed.at("duration").fail("a whole number of federation.step (" + format_duration(cfg.step_ns) +
                            ")");
  if (auto p = fed.find("pacing"))
    cfg.pacing = p->as_enum({"afap", "realtime"}) == "afap" ? Pacing::kAfap : Pacing::kRealtime;
  cfg.speed = fed.get_double("speed", 1.0, 0.01, 1000.0);
  if (auto p = fed.find("on_federate_loss"))
    cfg.on_federate_loss =
        p->as_enum({"abort", "continue"}) == "abort" ? LossPolicy::kAbort : LossPolicy::kContinue;
  if (auto p = fed.find("profile")) cfg.profile = p->as_enum({"local", "udp", "discovery_server"});
  cfg.step_deadline_ns = fed.get_duration("step_deadline", cfg.step_deadline_ns, 10 * kNsPerMs,
                                          3600 * kNsPerS);
  cfg.join_timeout_ns =
      fed.get_duration("join_timeout", cfg.join_timeout_ns, 100 * kNsPerMs, 3600 * kNsPerS);
  if (auto p = fed.find("step_thread"))
    cfg.step_in_receive_thread = p->as_enum({"receive", "main"}) == "receive";

  auto feds = root.at("federates");
  if (!feds.is_map() || feds.entries().empty())
    feds.fail("a mapping of federate names to {period, host}");
  for (const auto& [name, node] : feds.entries()) {
    FederateEntry e;
    e.name = name;
    e.line = node.line();
    if (!valid_name(name))
      node.fail("a federate name like 'vehicle/sprite-1' (letters, digits, -_. and one '/')");
    auto slash = name.find('/');
    e.type = name.substr(0, slash);
    e.instance = slash == std::string::npos ? name : name.substr(slash + 1);
    if (!node.is_null()) {
      node.allow_only({"period", "host", "required", "args"});
      if (auto p = node.find("period")) {
        if (p->is_scalar() && !p->as_string().empty() &&
            std::isalpha(static_cast<unsigned char>(p->as_string().back()))) {
          SimTimeNs period_ns = p->as_duration(cfg.step_ns);
          if (period_ns % cfg.step_ns != 0)
            p->fail("a multiple of federation.step (" + format_duration(cfg.step_ns) + ")");
          e.period = period_ns / cfg.step_ns;
        } else {
          e.period = p->as_int(1, 1'000'000);
        }
        if (cfg.duration_ns % (e.period * cfg.step_ns) != 0)
          p->fail("a period that divides federation.duration (" +
                  format_duration(cfg.duration_ns) + ")");
      }
      e.host = node.get_string("host", "local");
      e.required = node.get_bool("required", true);
      if (auto a = node.find("args"))
        for (const auto& item : a->items()) e.args.push_back(item.as_string());
    }
    cfg.federates.push_back(std::move(e));
  }
  if (cfg.federates.size() > 30) feds.fail("at most 30 federates");
  return cfg;
}

}  // namespace skyfed::core
