// Unit tests of scenario validation: each bad-input class gives file:line:col, the key path and
// what was expected (issue 2 item 6; DESIGN.md "Bad input").
#include <gtest/gtest.h>

#include "core/scenario.h"

using namespace skyfed::core;

namespace {

const char* kGood =
    "name: t\n"
    "seed: 3\n"
    "federation:\n"
    "  domain: 12\n"
    "  step: 10ms\n"
    "  duration: 2s\n"
    "federates:\n"
    "  vehicle/sprite-1: {period: 1}\n"
    "  guidance: {period: 50ms, host: other}\n"
    "  recorder:\n";

FederationConfig parse(const std::string& text) {
  return parse_federation(ConfigNode::load_string(text, "s.yaml"));
}

ConfigError error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ConfigError("", 0, 0, "", "");
}

std::string with(std::string base, const std::string& from, const std::string& to) {
  base.replace(base.find(from), from.size(), to);
  return base;
}

}  // namespace

TEST(Scenario, ParsesPeriodsHostsAndDefaults) {
  auto f = parse(kGood);
  EXPECT_EQ(f.name, "t");
  EXPECT_EQ(f.seed, 3u);
  EXPECT_EQ(f.domain, 12);
  EXPECT_EQ(f.step_ns, 10'000'000);
  EXPECT_EQ(f.total_steps(), 200);
  ASSERT_EQ(f.federates.size(), 3u);
  EXPECT_EQ(f.federates[0].type, "vehicle");
  EXPECT_EQ(f.federates[0].instance, "sprite-1");
  EXPECT_EQ(f.federates[1].period, 5);  // 50 ms / 10 ms
  EXPECT_EQ(f.federates[1].host, "other");
  EXPECT_EQ(f.federates[2].period, 1);
  EXPECT_EQ(f.pacing, Pacing::kAfap);
  EXPECT_EQ(f.on_federate_loss, LossPolicy::kAbort);
  EXPECT_TRUE(f.step_in_receive_thread);
}

TEST(Scenario, StepThreadMainOrReceive) {
  EXPECT_FALSE(parse(with(kGood, "  duration: 2s\n", "  duration: 2s\n  step_thread: main\n"))
                   .step_in_receive_thread);
  EXPECT_TRUE(parse(with(kGood, "  duration: 2s\n", "  duration: 2s\n  step_thread: receive\n"))
                  .step_in_receive_thread);
  auto e = error_of(with(kGood, "  duration: 2s\n", "  duration: 2s\n  step_thread: listener\n"));
  EXPECT_EQ(e.key_path(), "federation.step_thread");
  EXPECT_NE(e.expected().find("receive, main"), std::string::npos);
}

TEST(Scenario, UnknownTopLevelKey) {
  auto e = error_of(std::string(kGood) + "enviroment: {}\n");
  EXPECT_EQ(e.key_path(), "enviroment");
  EXPECT_EQ(e.line(), 11);
  EXPECT_NE(e.expected().find("known key"), std::string::npos);
}

TEST(Scenario, UnknownFederationKey) {
  auto e = error_of(with(kGood, "  step: 10ms\n", "  step: 10ms\n  stepp: 5ms\n"));
  EXPECT_EQ(e.key_path(), "federation.stepp");
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.column(), 3);
}

TEST(Scenario, WrongType) {
  auto e = error_of(with(kGood, "domain: 12", "domain: twelve"));
  EXPECT_EQ(e.key_path(), "federation.domain");
  EXPECT_NE(e.expected().find("whole number"), std::string::npos);
}

TEST(Scenario, OutOfRange) {
  auto e = error_of(with(kGood, "domain: 12", "domain: 300"));
  EXPECT_NE(e.expected().find("[0, 232]"), std::string::npos) << e.what();
  auto e2 = error_of(with(kGood, "{period: 1}", "{period: 0}"));
  EXPECT_EQ(e2.key_path(), "federates.vehicle/sprite-1.period");
}

TEST(Scenario, DurationWithoutUnit) {
  auto e = error_of(with(kGood, "duration: 2s", "duration: 2"));
  EXPECT_EQ(e.key_path(), "federation.duration");
  EXPECT_EQ(e.line(), 6);
  EXPECT_NE(e.expected().find("unit"), std::string::npos);
}

TEST(Scenario, PeriodsThatDoNotDivide) {
  auto e = error_of(with(kGood, "period: 50ms", "period: 55ms"));
  EXPECT_EQ(e.key_path(), "federates.guidance.period");
  EXPECT_NE(e.expected().find("multiple of federation.step (10ms)"), std::string::npos);
  auto e2 = error_of(with(kGood, "{period: 1}", "{period: 3}"));  // 200 steps % 3 != 0
  EXPECT_NE(e2.expected().find("divides federation.duration"), std::string::npos);
  auto e3 = error_of(with(kGood, "duration: 2s", "duration: 2005ms"));
  EXPECT_NE(e3.expected().find("whole number of federation.step"), std::string::npos);
}

TEST(Scenario, MissingRequiredKey) {
  auto e = error_of(with(kGood, "  duration: 2s\n", ""));
  EXPECT_EQ(e.key_path(), "federation.duration");
  EXPECT_NE(e.expected().find("required"), std::string::npos);
}

TEST(Scenario, BadFederateNameAndEnum) {
  auto e = error_of(with(kGood, "  recorder:\n", "  rec order/x/y:\n"));
  EXPECT_NE(e.expected().find("federate name"), std::string::npos);
  auto e2 = error_of(with(kGood, "  duration: 2s\n", "  duration: 2s\n  pacing: fast\n"));
  EXPECT_EQ(e2.key_path(), "federation.pacing");
  EXPECT_NE(e2.expected().find("afap, realtime"), std::string::npos);
}
