// The federation's DDS types (generated from idl/ by fastddsgen) with the traits the harness
// needs: PubSub type, the key a sample is kept under, and the topic catalog (docs/protocol.md).
#pragma once
#include <environmentPubSubTypes.h>
#include <federationPubSubTypes.h>
#include <linkPubSubTypes.h>
#include <testingPubSubTypes.h>
#include <vehiclePubSubTypes.h>

#include <mutex>
#include <string>
#include <vector>

namespace skyfed::dds {

namespace msg = ::skyfed::msg;

// A generated PubSub type whose getKey() may be called from several threads at once.
// fastddsgen's getKey() computes the key hash in buffers of the type object (m_keyBuffer, m_md5),
// and Fast DDS calls it on the one object a participant registers per type name, both from a
// thread that writes a sample and from the receive thread that files a received sample under
// its instance. A federate that reads and writes one type (the link, the ground, the onboard
// side, the test federates) had concurrent calls mix their keys: a received sample was filed
// under a wrong instance, and once the reader's instance limit was reached, one was rejected and
// never delivered (found by the completeness check of docs/protocol.md "Completeness"). One call
// at a time here; a key hash is 64 bytes of MD5, so the lock is held for well under a
// microsecond.
template <class Base>
class LockedKeyType : public Base {
 public:
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5 = false) override {
    std::lock_guard lock(key_mutex_);
    return Base::getKey(data, handle, force_md5);
  }

 private:
  std::mutex key_mutex_;
};

template <class T>
struct TopicTraits;

#define SKYFED_DATA_TYPE(T, KEY)                                            \
  template <>                                                               \
  struct TopicTraits<msg::T> {                                              \
    using PubSub = LockedKeyType<msg::T##PubSubType>;                       \
    static constexpr const char* kTypeName = #T;                            \
    static std::string key(const msg::T& s) { return s.KEY().to_string(); } \
  };

SKYFED_DATA_TYPE(VehicleState, vehicle)
SKYFED_DATA_TYPE(NavSolution, vehicle)
SKYFED_DATA_TYPE(GuidanceDemand, vehicle)
SKYFED_DATA_TYPE(GuidanceStatus, vehicle)
SKYFED_DATA_TYPE(EnvironmentSample, vehicle)
SKYFED_DATA_TYPE(RadioFrame, vehicle)
SKYFED_DATA_TYPE(RadioStatus, vehicle)
SKYFED_DATA_TYPE(LinkStats, vehicle)
SKYFED_DATA_TYPE(CounterSample, key)
SKYFED_DATA_TYPE(BlobSample, key)
// Control types (federation.idl); the "key" is only used for logging.
SKYFED_DATA_TYPE(FederateHello, name)
SKYFED_DATA_TYPE(ScenarioDistribution, run_id)
SKYFED_DATA_TYPE(Roster, run_id)
SKYFED_DATA_TYPE(RunState, run_id)
SKYFED_DATA_TYPE(StepGrant, run_id)
SKYFED_DATA_TYPE(StepDone, name)
SKYFED_DATA_TYPE(FederateReport, name)
SKYFED_DATA_TYPE(RunCommand, command)
#undef SKYFED_DATA_TYPE

// Control topic names (docs/protocol.md).
namespace control {
inline constexpr const char* kHello = "skyfed.Hello";
inline constexpr const char* kScenario = "skyfed.Scenario";
inline constexpr const char* kRoster = "skyfed.Roster";
inline constexpr const char* kRunState = "skyfed.RunState";
inline constexpr const char* kGrant = "skyfed.Grant";
inline constexpr const char* kDone = "skyfed.Done";
inline constexpr const char* kReport = "skyfed.Report";
inline constexpr const char* kCommand = "skyfed.Command";
}  // namespace control

// Topic names of the federation's data flow (DESIGN.md "Data flow").
namespace topic {
inline constexpr const char* kVehicleState = "VehicleState";
inline constexpr const char* kNavSolution = "NavSolution";
inline constexpr const char* kGuidanceDemand = "GuidanceDemand";
inline constexpr const char* kGuidanceStatus = "GuidanceStatus";
inline constexpr const char* kEnvironmentSample = "EnvironmentSample";
inline constexpr const char* kDownlinkTx = "RadioFrame.downlink.tx";
inline constexpr const char* kDownlinkRx = "RadioFrame.downlink.rx";
inline constexpr const char* kUplinkTx = "RadioFrame.uplink.tx";
inline constexpr const char* kUplinkRx = "RadioFrame.uplink.rx";
inline constexpr const char* kRadioStatus = "RadioStatus";
inline constexpr const char* kLinkStats = "LinkStats";
inline constexpr const char* kTestCounter = "test.Counter";
inline constexpr const char* kTestBlob = "test.Blob";
}  // namespace topic

// Calls `visit.template operator()<T>(topic)` for every data topic with its type, in catalog
// order: the one list of the federation's data topics (recorder, docs).
template <class Visitor>
void for_each_data_topic(Visitor&& visit) {
  visit.template operator()<msg::VehicleState>(topic::kVehicleState);
  visit.template operator()<msg::NavSolution>(topic::kNavSolution);
  visit.template operator()<msg::GuidanceDemand>(topic::kGuidanceDemand);
  visit.template operator()<msg::GuidanceStatus>(topic::kGuidanceStatus);
  visit.template operator()<msg::EnvironmentSample>(topic::kEnvironmentSample);
  visit.template operator()<msg::RadioFrame>(topic::kDownlinkTx);
  visit.template operator()<msg::RadioFrame>(topic::kDownlinkRx);
  visit.template operator()<msg::RadioFrame>(topic::kUplinkTx);
  visit.template operator()<msg::RadioFrame>(topic::kUplinkRx);
  visit.template operator()<msg::RadioStatus>(topic::kRadioStatus);
  visit.template operator()<msg::LinkStats>(topic::kLinkStats);
  visit.template operator()<msg::CounterSample>(topic::kTestCounter);
  visit.template operator()<msg::BlobSample>(topic::kTestBlob);
}

}  // namespace skyfed::dds
