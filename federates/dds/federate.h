// The federate programming model (DESIGN.md "The time protocol"): a federate is a class with
// configure(FederateConfig, Ports) and step(StepContext); the harness owns DDS (or the in-process
// hub), completeness and pacing. Inputs give "latest valid at or before t" per key; event inputs
// give samples once each in (valid time, source, seq) order; outputs stamp the header and fold
// every published sample into the federate's digest.
#pragma once
#include <spdlog/logger.h>

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/scenario.h"
#include "core/time.h"
#include "dds/store.h"
#include "dds/types.h"

namespace eprosima::fastdds::dds {
class TopicDataType;
}

namespace skyfed::dds {

enum class TopicKind { kState, kEvent };

// What a transport must provide. DDS processes and the in-process hub implement it.
class Transport {
 public:
  virtual ~Transport() = default;
  // Returns an opaque writer handle. `type` outlives the transport.
  using TypeFactory = std::function<eprosima::fastdds::dds::TopicDataType*()>;
  virtual void* make_writer(const std::string& topic, TopicKind kind,
                            eprosima::fastdds::dds::TopicDataType* type,
                            const TypeFactory& make_type) = 0;
  virtual void write(void* writer, void* sample) = 0;
  // `deliver` is called for each received sample, possibly on a transport thread.
  virtual void make_reader(const std::string& topic, TopicKind kind,
                           eprosima::fastdds::dds::TopicDataType* type,
                           const TypeFactory& make_type,
                           std::function<void(const void* sample)> deliver) = 0;
};

// 64-bit FNV-1a over the serialized (CDR) bytes of every published sample, in publication order.
class Digest {
 public:
  void fold(const unsigned char* data, std::size_t size);
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

struct FederateConfig {
  std::string name;      // "vehicle/sprite-1"
  std::string type;      // "vehicle"
  std::string instance;  // "sprite-1"
  std::int64_t period = 1;
  core::FederationConfig federation;
  core::ConfigNode scenario;  // the whole scenario document
  std::shared_ptr<spdlog::logger> log;
  std::string run_dir;  // where the federate may write files ("" when validating)
  bool validate_only = false;
};

struct StepContext {
  std::uint64_t step = 0;     // base step index k
  core::SimTimeNs t_ns = 0;   // k * dt: inputs are read at this time
  core::SimTimeNs t_end_ns = 0;  // t_ns + period * dt: outputs become valid here
  bool final_step = false;    // drain step after the end (only for federates that ask)
  std::vector<msg::RunCommand> commands;  // operator commands applied at this boundary
};

class Ports;

class Federate {
 public:
  virtual ~Federate() = default;
  // Reads the federate's scenario section, declares its inputs and outputs. Throws ConfigError.
  virtual void configure(const FederateConfig& config, Ports& ports) = 0;
  // Advances from ctx.t_ns to ctx.t_end_ns.
  virtual void step(StepContext& ctx) = 0;
  // Whether it wants the drain step after the last one (recorders).
  virtual bool wants_final_step() const { return false; }
  // Statistics for the summary (JSON object text) and a last chance to flush files.
  virtual std::string finish() { return "{}"; }
  // One short line for the operator's progress display after a step ("waypoint 2 of 5",
  // "downlink up, queue 3.1 kB"); "" when it has nothing to show. At most 95 characters. Asked
  // a few times per wall second, not every step: build the text here, not in step().
  virtual std::string status_text() const { return {}; }
  // Non-empty after a step: this federate asks that the run end after the step, for this reason
  // (e.g. guidance: "mission complete: landed"). The run's outcome is then "completed".
  virtual std::string end_request() const { return {}; }
  // A line for the operator, shown once by `skyfed run` above the progress line and in the
  // orchestrator's log ("ground station: http://127.0.0.1:8080/  token …", "lost link at 75 s");
  // returns it and forgets it. At most 199 characters.
  virtual std::string take_notice() { return {}; }
};

template <class T>
class Input;
template <class T>
class EventInput;
template <class T>
class Output;

// Declared inputs and outputs of one federate, over one transport.
class Ports {
 public:
  Ports(Transport* transport, std::string federate_name);
  ~Ports();
  Ports(const Ports&) = delete;
  Ports& operator=(const Ports&) = delete;

  template <class T>
  Input<T>& input(const std::string& topic);
  template <class T>
  EventInput<T>& events(const std::string& topic);
  template <class T>
  Output<T>& output(const std::string& topic);

  const std::string& name() const { return name_; }
  void set_incarnation(std::uint32_t inc) { incarnation_ = inc; }
  std::uint32_t incarnation() const { return incarnation_; }
  void set_step(const StepContext* ctx) { ctx_ = ctx; }
  const StepContext& step_context() const;

  std::uint64_t digest() const { return digest_.value(); }
  std::uint64_t samples_published() const { return published_; }
  // Cumulative counts of what this federate published, per topic.
  std::vector<std::pair<std::string, std::uint64_t>> published_counts() const;
  // Topics this federate reads / writes.
  bool reads(const std::string& topic) const { return readers_.count(topic) != 0; }
  std::vector<std::string> input_topics() const;
  std::vector<std::string> output_topics() const;
  // Rejoined late: a source it has heard nothing from yet is not waited for (docs/protocol.md).
  void set_late_joiner(bool late) {
    std::lock_guard lock(count_mutex_);
    late_joiner_ = late;
  }
  // Blocks until every (topic, source, incarnation) this federate reads has delivered at least
  // `count` samples; false on timeout (then *missing says what is missing).
  bool wait_complete(const msg::StepGrant& grant, std::int64_t timeout_ns, std::string* missing);

  // Internal, used by Input/Output.
  void on_received(const std::string& topic, const msg::SampleHeader& header);
  void fold_published(const std::string& topic, eprosima::fastdds::dds::TopicDataType* type,
                      void* sample);
  eprosima::fastdds::dds::TopicDataType* type_for(const std::string& type_name,
                                                  std::function<eprosima::fastdds::dds::TopicDataType*()> make);
  Transport* transport() const { return transport_; }

 private:
  struct ReaderBase {
    virtual ~ReaderBase() = default;
  };
  struct WriterBase {
    virtual ~WriterBase() = default;
  };
  template <class Reader, class T>
  Reader& declare_reader(const std::string& topic, TopicKind kind);
  template <class T>
  friend class Input;
  template <class T>
  friend class EventInput;
  template <class T>
  friend class Output;

  Transport* transport_;
  std::string name_;
  std::uint32_t incarnation_ = 1;
  bool late_joiner_ = false;  // count_mutex_
  const StepContext* ctx_ = nullptr;
  std::map<std::string, std::unique_ptr<ReaderBase>> readers_;
  std::map<std::string, std::unique_ptr<WriterBase>> writers_;
  std::map<std::string, std::unique_ptr<eprosima::fastdds::dds::TopicDataType>> types_;
  Digest digest_;
  std::uint64_t published_ = 0;
  std::map<std::string, std::uint64_t> published_counts_;

  std::mutex count_mutex_;
  std::condition_variable count_cv_;
  // What arrived per (topic, source incarnation): the first sequence number and the end of the
  // unbroken run from it. A writer numbers its samples 1, 2, … and reliable delivery is in order,
  // so `contiguous >= count` (from 1, or from the first one heard by a late joiner) means all
  // of them; a gap (`gap_at`, the first sequence number skipped) is never filled and makes the
  // completeness wait fail at the step deadline with what is missing, instead of a step that
  // silently lacks a sample.
  struct Received {
    std::uint64_t first = 0;
    std::uint64_t contiguous = 0;
    std::uint64_t gap_at = 0;
  };
  std::map<std::pair<std::string, SourceId>, Received> received_;
};

template <class T>
class Input : public Ports::ReaderBase {
 public:
  std::optional<T> latest(const std::string& key, core::SimTimeNs t_ns) {
    return store_.latest(key, t_ns);
  }
  std::vector<T> latest_all(core::SimTimeNs t_ns) { return store_.latest_all(t_ns); }
  StateStore<T>& store() { return store_; }

 private:
  StateStore<T> store_;
};

template <class T>
class EventInput : public Ports::ReaderBase {
 public:
  std::vector<T> take_until(core::SimTimeNs t_ns) { return store_.take_until(t_ns); }
  std::vector<T> take_produced_before(std::uint64_t step) {
    return store_.take_produced_before(step);
  }
  EventStore<T>& store() { return store_; }

 private:
  EventStore<T> store_;
};

template <class T>
class Output : public Ports::WriterBase {
 public:
  Output(Ports* ports, std::string topic, void* handle,
         eprosima::fastdds::dds::TopicDataType* type)
      : ports_(ports), topic_(std::move(topic)), handle_(handle), type_(type) {}
  // Publishes `sample` valid at the end of the current step (or at `valid_ns`, which must lie
  // in (t, t_end] of the step: nothing published can be seen in the step that made it).
  void write(T& sample, std::optional<core::SimTimeNs> valid_ns = std::nullopt) {
    const StepContext& ctx = ports_->step_context();
    const core::SimTimeNs v = valid_ns.value_or(ctx.t_end_ns);
    if (v <= ctx.t_ns && !ctx.final_step)
      throw std::logic_error(topic_ + ": a sample must become valid after the step start");
    auto& h = sample.header();
    h.source(ports_->name());
    h.incarnation(ports_->incarnation());
    h.seq(++seq_);
    h.valid_ns(v);
    h.step(ctx.step);
    ports_->fold_published(topic_, type_, &sample);
    ports_->transport()->write(handle_, &sample);
  }
  std::uint64_t count() const { return seq_; }

 private:
  Ports* ports_;
  std::string topic_;
  void* handle_;
  eprosima::fastdds::dds::TopicDataType* type_;
  std::uint64_t seq_ = 0;
};

template <class Reader, class T>
Reader& Ports::declare_reader(const std::string& topic, TopicKind kind) {
  if (readers_.count(topic)) throw std::logic_error("input declared twice: " + topic);
  auto reader = std::make_unique<Reader>();
  Reader* raw = reader.get();
  auto* type = type_for(TopicTraits<T>::kTypeName,
                        [] { return new typename TopicTraits<T>::PubSub(); });
  readers_[topic] = std::move(reader);
  transport_->make_reader(topic, kind, type,
                          [] { return new typename TopicTraits<T>::PubSub(); },
                          [this, raw, topic](const void* p) {
    const T& s = *static_cast<const T*>(p);
    // A federate never reads back its own samples (DDS delivers them to a reader of the same
    // participant asynchronously, so keeping them would break determinism).
    if (s.header().source() == name_) return;
    raw->store().add(s);
    on_received(topic, s.header());
  });
  return *raw;
}

template <class T>
Input<T>& Ports::input(const std::string& topic) {
  return declare_reader<Input<T>, T>(topic, TopicKind::kState);
}

template <class T>
EventInput<T>& Ports::events(const std::string& topic) {
  return declare_reader<EventInput<T>, T>(topic, TopicKind::kEvent);
}

template <class T>
Output<T>& Ports::output(const std::string& topic) {
  if (writers_.count(topic)) throw std::logic_error("output declared twice: " + topic);
  auto* type = type_for(TopicTraits<T>::kTypeName,
                        [] { return new typename TopicTraits<T>::PubSub(); });
  void* handle = transport_->make_writer(topic, TopicKind::kState, type,
                                         [] { return new typename TopicTraits<T>::PubSub(); });
  auto writer = std::make_unique<Output<T>>(this, topic, handle, type);
  Output<T>* raw = writer.get();
  writers_[topic] = std::move(writer);
  published_counts_[topic] = 0;
  return *raw;
}

}  // namespace skyfed::dds
