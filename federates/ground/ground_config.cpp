// The `ground:` scenario section with precise errors (issue 8; DESIGN.md "Bad input").
#include "ground/ground_config.h"

#include <arpa/inet.h>

#include <algorithm>
#include <charconv>

namespace skyfed::ground {

std::optional<HostPort> parse_host_port(const std::string& text, bool allow_port_zero,
                                        std::string* why) {
  auto fail = [&](const std::string& w) -> std::optional<HostPort> {
    if (why) *why = w;
    return std::nullopt;
  };
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) return fail("host:port, e.g. 127.0.0.1:8080");
  HostPort hp;
  hp.host = text.substr(0, colon);
  const std::string port = text.substr(colon + 1);
  auto [p, ec] = std::from_chars(port.data(), port.data() + port.size(), hp.port);
  if (ec != std::errc() || p != port.data() + port.size() || hp.port < (allow_port_zero ? 0 : 1) ||
      hp.port > 65535) {
    return fail(std::string("a port ") + (allow_port_zero ? "0" : "1") + "..65535 after ':'");
  }
  in_addr addr{};
  if (hp.host != "localhost" && inet_pton(AF_INET, hp.host.c_str(), &addr) != 1) {
    return fail("a dotted IPv4 address or localhost before ':'");
  }
  return hp;
}

bool is_loopback_host(const std::string& host) {
  if (host == "localhost") return true;
  in_addr addr{};
  if (inet_pton(AF_INET, host.c_str(), &addr) != 1) return false;
  return (ntohl(addr.s_addr) >> 24) == 127;
}

namespace {
HostPort host_port_at(const core::ConfigNode& n, bool allow_zero) {
  std::string why;
  auto hp = parse_host_port(n.as_string(), allow_zero, &why);
  if (!hp) n.fail(why);
  return *hp;
}
}  // namespace

GroundSettings load_ground_settings(const core::ConfigNode& node) {
  GroundSettings s;
  if (node.is_null()) return s;
  node.allow_only({"http", "web_assets", "archive", "archive_batch_packets", "archive_batch_time",
                   "stale_factor", "los_timeout", "history_samples", "heartbeat_period",
                   "command_verify_timeout", "udp_bridge", "web_update_hz", "plots", "commands"});
  if (auto n = node.find("http")) {
    if (n->is_scalar() && n->as_string() == "off") {
      s.web = WebMode::kOff;
    } else {
      s.http = host_port_at(*n, true);
      s.web = WebMode::kOn;
    }
  }
  s.web_update_hz = node.get_double("web_update_hz", s.web_update_hz, 0.1, 1000.0);
  if (auto n = node.find("plots")) {
    if (!n->is_sequence()) n->fail("a list of parameter names");
    for (const auto& p : n->items()) s.plots.push_back(p.as_string());
  }
  if (auto n = node.find("commands")) {
    if (!n->is_sequence()) n->fail("a list of {at, command, args}");
    for (const auto& c : n->items()) {
      c.allow_only({"at", "command", "args"});
      ScriptedCommand sc;
      sc.at_ns = c.at("at").as_duration(0);
      sc.name = c.at("command").as_string();
      if (auto a = c.find("args")) {
        if (!a->is_map() && !a->is_null()) a->fail("a mapping of argument names to values");
        if (a->is_map())
          for (const auto& [k, v] : a->entries()) sc.args.emplace_back(k, v.as_string());
      }
      sc.node = c;
      s.commands.push_back(std::move(sc));
    }
    std::stable_sort(
        s.commands.begin(), s.commands.end(),
        [](const ScriptedCommand& a, const ScriptedCommand& b) { return a.at_ns < b.at_ns; });
  }
  if (auto n = node.find("web_assets")) s.web_assets = n->as_string();
  s.archive_path = node.get_string("archive", s.archive_path);
  s.archive_batch_packets =
      static_cast<int>(node.get_int("archive_batch_packets", s.archive_batch_packets, 1, 1000000));
  s.archive_batch_time_ns =
      node.get_duration("archive_batch_time", s.archive_batch_time_ns, 1, 3600 * core::kNsPerS);
  s.stale_factor = node.get_double("stale_factor", s.stale_factor, 1.0, 1000.0);
  s.los_timeout_ns = node.get_duration("los_timeout", s.los_timeout_ns, 1);
  s.history_samples =
      static_cast<int>(node.get_int("history_samples", s.history_samples, 10, 1000000));
  s.heartbeat_period_ns = node.get_duration("heartbeat_period", s.heartbeat_period_ns, 0);
  s.command_verify_timeout_ns =
      node.get_duration("command_verify_timeout", s.command_verify_timeout_ns, 1);
  if (auto b = node.find("udp_bridge")) {
    b->allow_only({"enabled", "forward", "listen", "allow_non_loopback"});
    auto& u = s.udp_bridge;
    u.enabled = b->get_bool("enabled", true);
    u.allow_non_loopback = b->get_bool("allow_non_loopback", false);
    if (auto n = b->find("forward")) {
      u.forward = host_port_at(*n, false);
      if (!u.allow_non_loopback && !is_loopback_host(u.forward.host)) {
        n->fail("a loopback address (127.x.x.x) unless allow_non_loopback: true");
      }
    }
    if (auto n = b->find("listen")) {
      u.listen = host_port_at(*n, true);
      if (!u.allow_non_loopback && !is_loopback_host(u.listen.host)) {
        n->fail("a loopback address (127.x.x.x) unless allow_non_loopback: true");
      }
    }
  }
  return s;
}

}  // namespace skyfed::ground
