// Ports: digest and counting of published samples, completeness wait on received counts
// (DESIGN.md "Completeness"; docs/protocol.md).
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <algorithm>
#include <chrono>

#include "dds/federate.h"

namespace skyfed::dds {

void Digest::fold(const unsigned char* data, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    h_ ^= data[i];
    h_ *= 0x100000001b3ull;
  }
}

Ports::Ports(Transport* transport, std::string federate_name)
    : transport_(transport), name_(std::move(federate_name)) {}

Ports::~Ports() = default;

const StepContext& Ports::step_context() const {
  if (!ctx_) throw std::logic_error(name_ + ": outputs may only be written during step()");
  return *ctx_;
}

eprosima::fastdds::dds::TopicDataType* Ports::type_for(
    const std::string& type_name, std::function<eprosima::fastdds::dds::TopicDataType*()> make) {
  auto& slot = types_[type_name];
  if (!slot) slot.reset(make());
  return slot.get();
}

void Ports::fold_published(const std::string& topic, eprosima::fastdds::dds::TopicDataType* type,
                           void* sample) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type->getSerializedSizeProvider(sample)());
  if (!type->serialize(sample, &payload))
    throw std::runtime_error(name_ + ": cannot serialize a sample of " + topic);
  // The topic name is folded too, so equal samples on different topics differ.
  digest_.fold(reinterpret_cast<const unsigned char*>(topic.data()), topic.size());
  digest_.fold(payload.data, payload.length);
  ++published_;
  ++published_counts_[topic];
}

std::vector<std::pair<std::string, std::uint64_t>> Ports::published_counts() const {
  return {published_counts_.begin(), published_counts_.end()};
}

std::vector<std::string> Ports::input_topics() const {
  std::vector<std::string> out;
  for (const auto& [t, r] : readers_) out.push_back(t);
  return out;
}

std::vector<std::string> Ports::output_topics() const {
  std::vector<std::string> out;
  for (const auto& [t, w] : writers_) out.push_back(t);
  return out;
}

void Ports::on_received(const std::string& topic, const msg::SampleHeader& header) {
  {
    std::lock_guard lock(count_mutex_);
    auto& r = received_[{topic, SourceId{header.source().to_string(), header.incarnation()}}];
    const std::uint64_t seq = header.seq();
    if (r.first == 0) {
      r.first = r.contiguous = seq;
    } else if (seq == r.contiguous + 1 && r.gap_at == 0) {
      r.contiguous = seq;
    } else if (seq > r.contiguous + 1 && r.gap_at == 0) {
      r.gap_at = r.contiguous + 1;
    }
  }
  count_cv_.notify_all();
}

bool Ports::wait_complete(const msg::StepGrant& grant, std::int64_t timeout_ns,
                          std::string* missing) {
  auto satisfied = [&](std::string* why) {
    for (const auto& wc : grant.counts()) {
      const std::string topic = wc.topic().to_string();
      if (!readers_.count(topic)) continue;
      if (wc.source() == name_) continue;  // own samples are never read back
      auto it = received_.find({topic, SourceId{wc.source().to_string(), wc.incarnation()}});
      if (it == received_.end() && late_joiner_) continue;
      const Received r = it == received_.end() ? Received{} : it->second;
      // Not a late joiner: the samples count from the writer's first one.
      const bool from_start = r.first == 1 || late_joiner_;
      const std::uint64_t have = from_start ? r.contiguous : 0;
      if (have < wc.count()) {
        if (why) {
          *why = topic + " from " + wc.source().to_string() + ": have " + std::to_string(have) +
                 " of " + std::to_string(wc.count());
          if (r.gap_at != 0)
            *why += " (sample " + std::to_string(r.gap_at) + " never arrived; later ones did)";
          else if (!from_start && r.first != 0)
            *why += " (the first sample heard was " + std::to_string(r.first) + ")";
        }
        return false;
      }
    }
    return true;
  };
  std::unique_lock lock(count_mutex_);
  if (satisfied(nullptr)) return true;
  const bool ok = count_cv_.wait_for(lock, std::chrono::nanoseconds(timeout_ns),
                                     [&] { return satisfied(nullptr); });
  if (!ok && missing) satisfied(missing);
  return ok;
}

}  // namespace skyfed::dds
