// DdsTransport: data topics of a federate process over Fast DDS.
#include "dds/endpoints.h"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>

#include <mutex>

namespace skyfed::dds {

namespace fdds = eprosima::fastdds::dds;

struct DdsTransport::Listener : public fdds::DataReaderListener {
  Listener(fdds::TopicDataType* t, std::function<void(const void*)> d)
      : type(t), deliver(std::move(d)), buffer(t->createData()) {}
  ~Listener() override { type->deleteData(buffer); }
  // The type instance is the listener's own: it outlives every callback.
  // Fast DDS calls this from more than one thread: the transport's receive thread for remote
  // writers, and the writing thread itself for a writer of the same participant (a federate that
  // reads a topic it also writes gets its own samples that way; Ports drops them). The shared
  // `buffer` is therefore taken under a lock, so that one take cannot overwrite another's sample
  // before it is delivered. (The sample loss seen in the blob benchmark was the key-hash race of
  // types.h, not this; docs/protocol.md "Threads of a federate process".)
  void on_data_available(fdds::DataReader* reader) override {
    std::lock_guard lock(mutex);
    fdds::SampleInfo info;
    while (reader->take_next_sample(buffer, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      if (info.valid_data) deliver(buffer);
  }
  std::unique_ptr<fdds::TopicDataType> type;
  std::function<void(const void*)> deliver;
  void* buffer;
  fdds::DataReader* reader = nullptr;
  std::mutex mutex;
};

DdsTransport::DdsTransport(Participant& participant) : participant_(participant) {}

DdsTransport::~DdsTransport() { close(); }

void DdsTransport::close() {
  for (auto& l : listeners_)
    if (l->reader) {
      l->reader->set_listener(nullptr);
      l->reader = nullptr;
    }
}

void* DdsTransport::make_writer(const std::string& topic, TopicKind, fdds::TopicDataType* type,
                                const std::function<fdds::TopicDataType*()>& make_type) {
  auto* w = participant_.writer(participant_.topic(topic, type->getName(), make_type),
                                QosClass::kData);
  writers_[topic] = w;
  return w;
}

void DdsTransport::write(void* writer, void* sample) {
  if (!static_cast<fdds::DataWriter*>(writer)->write(sample))
    throw std::runtime_error("DDS write failed (history full or writer deleted)");
}

void DdsTransport::make_reader(const std::string& topic, TopicKind, fdds::TopicDataType* type,
                               const std::function<fdds::TopicDataType*()>& make_type,
                               std::function<void(const void*)> deliver) {
  auto listener = std::make_unique<Listener>(make_type(), std::move(deliver));
  listener->reader = participant_.reader(
      participant_.topic(topic, type->getName(), make_type), QosClass::kData, listener.get());
  readers_[topic] = listener->reader;
  listeners_.push_back(std::move(listener));
}

int DdsTransport::reader_matched(const std::string& topic) const {
  auto it = readers_.find(topic);
  if (it == readers_.end()) return -1;
  fdds::SubscriptionMatchedStatus st;
  it->second->get_subscription_matched_status(st);
  return st.current_count;
}

int DdsTransport::writer_matched(const std::string& topic) const {
  auto it = writers_.find(topic);
  if (it == writers_.end()) return -1;
  fdds::PublicationMatchedStatus st;
  it->second->get_publication_matched_status(st);
  return st.current_count;
}

}  // namespace skyfed::dds
