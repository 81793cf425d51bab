// Typed DDS endpoints over a Participant: the data transport used by Ports, and the control
// readers/writers used by the step-protocol client and the orchestrator (docs/protocol.md).
#pragma once
#include <algorithm>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

#include "dds/federate.h"
#include "dds/participant.h"

namespace skyfed::dds {

// Data topics of federates over DDS.
class DdsTransport : public Transport {
 public:
  explicit DdsTransport(Participant& participant);
  ~DdsTransport() override;
  // Detaches every listener; call before the Ports that receive the samples go away.
  void close();
  // Matched remote endpoints of this process's reader/writer of `topic` (-1: none declared).
  int reader_matched(const std::string& topic) const;
  int writer_matched(const std::string& topic) const;
  void* make_writer(const std::string& topic, TopicKind kind,
                    eprosima::fastdds::dds::TopicDataType* type,
                    const std::function<eprosima::fastdds::dds::TopicDataType*()>& make_type) override;
  void write(void* writer, void* sample) override;
  void make_reader(const std::string& topic, TopicKind kind,
                   eprosima::fastdds::dds::TopicDataType* type,
                   const std::function<eprosima::fastdds::dds::TopicDataType*()>& make_type,
                   std::function<void(const void* sample)> deliver) override;

 private:
  struct Listener;
  Participant& participant_;
  std::vector<std::unique_ptr<Listener>> listeners_;
  std::map<std::string, eprosima::fastdds::dds::DataReader*> readers_;
  std::map<std::string, eprosima::fastdds::dds::DataWriter*> writers_;
};

// A control-topic reader that queues samples and counts matched writers; waits are bounded.
template <class T>
class ControlReader : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using OnSample = std::function<void(const T&, const eprosima::fastdds::dds::SampleInfo&)>;
  using OnMatch = std::function<void(const eprosima::fastdds::dds::SubscriptionMatchedStatus&)>;

  ControlReader(Participant& p, const std::string& topic, QosClass qos, OnSample on_sample = {},
                OnMatch on_match = {})
      : on_sample_(std::move(on_sample)), on_match_(std::move(on_match)) {
    reader_ = p.reader(p.topic<typename TopicTraits<T>::PubSub>(topic), qos, this);
  }
  ~ControlReader() override { reader_->set_listener(nullptr); }

  // Next queued sample, waiting up to timeout; nullopt on timeout or when woken by interrupt().
  std::optional<T> next(std::chrono::nanoseconds timeout) {
    std::unique_lock lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return !queue_.empty() || interrupted_ || poked_; });
    poked_ = false;
    if (queue_.empty()) return std::nullopt;
    T s = std::move(queue_.front());
    queue_.pop_front();
    return s;
  }
  // Every queued sample once at least min_count are queued, or whatever is queued when the
  // timeout passes or interrupt() is called. One wake-up for a batch the caller knows is coming
  // (the orchestrator's step-done barrier) instead of one per sample.
  std::deque<T> take_at_least(std::size_t min_count, std::chrono::nanoseconds timeout) {
    std::unique_lock lock(mutex_);
    wake_at_ = std::max<std::size_t>(min_count, 1);
    cv_.wait_for(lock, timeout,
                 [&] { return queue_.size() >= min_count || interrupted_ || poked_; });
    poked_ = false;
    wake_at_ = 1;
    std::deque<T> out;
    out.swap(queue_);
    return out;
  }
  bool empty() {
    std::lock_guard lock(mutex_);
    return queue_.empty();
  }
  std::deque<T> take_all() {
    std::lock_guard lock(mutex_);
    std::deque<T> out;
    out.swap(queue_);
    return out;
  }
  // Wakes any waiter (signal handling, loss detection).
  void interrupt() {
    {
      std::lock_guard lock(mutex_);
      interrupted_ = true;
    }
    cv_.notify_all();
  }
  void clear_interrupt() {
    std::lock_guard lock(mutex_);
    interrupted_ = false;
  }
  int matched() const { return matched_.load(); }
  int ever_matched() const { return ever_matched_.load(); }
  // Makes the current or next wait of next()/take_at_least() return (once), e.g. when another
  // topic brought something the waiting thread must look at.
  void poke() {
    {
      std::lock_guard lock(mutex_);
      poked_ = true;
    }
    cv_.notify_all();
  }
  // A handler called in the DDS listener thread for each sample before it is queued; when it
  // returns true the sample is consumed there and not queued. Set before samples can arrive
  // (right after construction); it must outlive the reader or be made inert.
  using Handler = std::function<bool(const T&)>;
  void set_handler(Handler handler) {
    auto h = handler ? std::make_shared<const Handler>(std::move(handler)) : nullptr;
    std::lock_guard lock(mutex_);
    handler_ = std::move(h);
  }
  // Lets other conditions wake next() (e.g. a child process exit).
  std::mutex& mutex() { return mutex_; }
  std::condition_variable& cv() { return cv_; }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    std::shared_ptr<const Handler> handler;
    {
      std::lock_guard lock(mutex_);
      handler = handler_;
    }
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (on_sample_) on_sample_(sample, info);
      if (handler && (*handler)(sample)) continue;
      bool wake;
      {
        std::lock_guard lock(mutex_);
        queue_.push_back(std::move(sample));
        wake = queue_.size() >= wake_at_;
      }
      if (wake) cv_.notify_all();
    }
  }
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
    matched_ = status.current_count;
    if (status.current_count_change > 0) ever_matched_ += status.current_count_change;
    if (on_match_) on_match_(status);
    cv_.notify_all();
  }

 private:
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  OnSample on_sample_;
  OnMatch on_match_;
  std::shared_ptr<const Handler> handler_;  // mutex_
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<T> queue_;
  bool interrupted_ = false;
  bool poked_ = false;
  std::size_t wake_at_ = 1;  // queue length at which a new sample wakes waiters (mutex_)
  std::atomic<int> matched_{0};
  std::atomic<int> ever_matched_{0};
};

template <class T>
class ControlWriter {
 public:
  ControlWriter(Participant& p, const std::string& topic, QosClass qos) {
    writer_ = p.writer(p.topic<typename TopicTraits<T>::PubSub>(topic), qos);
  }
  void write(T& sample) {
    if (writer_->write(&sample) != true) throw std::runtime_error("DDS write failed");
  }
  // Waits until every matched reader acknowledged what was written (bounded).
  bool wait_acked(std::chrono::nanoseconds timeout) {
    auto secs = std::chrono::duration_cast<std::chrono::seconds>(timeout);
    auto ns = timeout - secs;
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<std::int32_t>(secs.count()), static_cast<std::uint32_t>(ns.count()))) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }
  eprosima::fastdds::dds::DataWriter* get() const { return writer_; }

 private:
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace skyfed::dds
