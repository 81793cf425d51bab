// Participant creation from the XML profiles and topic QoS (docs/protocol.md "QoS").
#include "dds/participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "dds/thread_id.h"

namespace skyfed::dds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

std::string profiles_dir() {
  if (const char* env = std::getenv("SKYFED_PROFILES_DIR")) return env;
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path();
       dir = dir.parent_path()) {
    if (fs::is_regular_file(dir / "deploy/profiles/local.xml", ec))
      return (dir / "deploy/profiles").string();
  }
  return "deploy/profiles";
}

namespace {

std::vector<std::string> split_list(const char* text) {
  std::vector<std::string> out;
  if (!text) return out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

void load_profiles_once(const std::string& profile) {
  static std::mutex mutex;
  static std::map<std::string, bool> loaded;
  std::lock_guard lock(mutex);
  if (loaded[profile]) return;
  // Do not let a stray DEFAULT_FASTDDS_PROFILES.xml in the working folder change our QoS.
  setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  const std::string path = profiles_dir() + "/" + profile + ".xml";
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("cannot load DDS profile " + path);
  loaded[profile] = true;
}

rtps::Locator_t udp_locator(const std::string& address, std::uint32_t port = 0) {
  rtps::Locator_t loc;
  loc.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(loc, address);
  loc.port = port;
  return loc;
}

// RTPS well-known ports (RTPS 2.2 §9.6.1.1, Fast DDS defaults PB 7400, DG 250, PG 2, d1 10,
// d3 11): a participant's metatraffic unicast port and user unicast port, which is also the
// number of its shared-memory port (/dev/shm/fastrtps_port<N>).
constexpr int kPortBase = 7400, kDomainGain = 250, kParticipantGain = 2;
// Participant ids a participant's discovery reaches on a host: its initial peers cover the ids
// 0 .. kMaxInitialPeersRange-1 (deploy/profiles/*.xml `maxInitialPeersRange` says the same). A
// participant with a higher id is heard by nobody that does not already know it.
constexpr int kMaxInitialPeersRange = 40;
int metatraffic_unicast_port(int domain, int id) {
  return kPortBase + kDomainGain * domain + 10 + kParticipantGain * id;
}
int user_unicast_port(int domain, int id) {
  return kPortBase + kDomainGain * domain + 11 + kParticipantGain * id;
}

bool udp_port_free(int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return true;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return ok;
}

// Participant ids to try, best first, for a shared-memory profile. Fast DDS's automatic choice
// takes the lowest id whose UDP port is free, which after a crash is the dead process's id; its
// shared-memory port file outlives it, and the other participants of the run keep the dead
// segment mapped, so a restarted federate that reuses the id hears nothing (found with the
// rejoin test, Federation.KilledFederateUnderContinue…). Ids whose port file does not exist come
// first, then those with the oldest port files; ids held by a live participant (UDP port taken)
// are left out. Only ids the initial peers reach are candidates: port files stay behind after
// every run, so "absent first" alone moved each run of a domain to higher ids, and after about
// eight runs of five participants the orchestrator and its federates took ids beyond the range
// and never discovered each other ("did not match their DDS endpoints within the join
// timeout"); the oldest port file in range is then the one reused.
// Shared-memory files some live process has mapped (from /proc/*/maps).
std::set<std::string> mapped_shm_files() {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& proc : std::filesystem::directory_iterator("/proc", ec)) {
    std::ifstream maps(proc.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      const auto at = line.find("/dev/shm/");
      if (at != std::string::npos) out.insert(line.substr(at));
    }
  }
  return out;
}

std::vector<int> participant_id_candidates(int domain) {
  std::vector<int> fresh;
  std::vector<std::pair<std::filesystem::file_time_type, int>> used;
  const std::set<std::string> mapped = mapped_shm_files();
  for (int id = 0; id < kMaxInitialPeersRange; ++id) {
    const int meta = metatraffic_unicast_port(domain, id);
    if (meta > 65535) break;
    if (!udp_port_free(meta)) continue;
    std::error_code ec;
    const std::string port = "fastrtps_port" + std::to_string(user_unicast_port(domain, id));
    const std::filesystem::path file = "/dev/shm/" + port;
    // A port file nobody maps is left over from a process killed in an earlier run (a clean
    // exit removes it); reusing it failed, so it is removed with its mutex and the id is fresh.
    // One still mapped by a live participant (a dead member of this run) is kept and avoided.
    if (std::filesystem::exists(file, ec) && !mapped.count(file.string())) {
      std::filesystem::remove(file, ec);
      std::filesystem::remove("/dev/shm/sem." + port + "_mutex", ec);
    }
    const auto mtime = std::filesystem::last_write_time(file, ec);
    if (ec)
      fresh.push_back(id);
    else
      used.emplace_back(mtime, id);
  }
  std::sort(used.begin(), used.end());
  for (const auto& [t, id] : used) fresh.push_back(id);
  return fresh;
}

}  // namespace

Participant::Participant(const ParticipantOptions& options) {
  // Links thread_id.cpp into every executable with a participant, whose `syscall` serves Fast
  // DDS's per-check gettid from a per-thread cache (see there).
  (void)cached_thread_id();
  load_profiles_once(options.profile);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  const std::string profile_name = "skyfed_" + options.profile;
  if (factory->get_participant_qos_from_profile(profile_name, qos) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("DDS profile " + profile_name + " not found in " + profiles_dir());
  qos.name(options.name.empty() ? "skyfed" : options.name);

  std::string iface = options.interface_address;
  if (iface.empty())
    if (const char* env = std::getenv("SKYFED_DDS_INTERFACE")) iface = env;
  std::vector<std::string> peers = options.peers;
  if (peers.empty()) peers = split_list(std::getenv("SKYFED_DDS_PEERS"));

  if (options.profile == "udp" && (!iface.empty() || !peers.empty())) {
    if (iface.empty()) iface = "127.0.0.1";
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList = {iface};
    udp->maxInitialPeersRange = kMaxInitialPeersRange;
    qos.transport().user_transports = {udp};
    qos.transport().use_builtin_transports = false;
    auto& builtin = qos.wire_protocol().builtin;
    builtin.metatrafficUnicastLocatorList.clear();
    builtin.metatrafficUnicastLocatorList.push_back(udp_locator(iface));
    builtin.initialPeersList.clear();
    builtin.initialPeersList.push_back(udp_locator(iface));
    for (const auto& p : peers) builtin.initialPeersList.push_back(udp_locator(p));
    qos.wire_protocol().default_unicast_locator_list.clear();
    qos.wire_protocol().default_unicast_locator_list.push_back(udp_locator(iface));
  }
  if (options.profile == "discovery_server") {
    if (const char* env = std::getenv("SKYFED_DDS_SERVER")) {
      std::string s = env;
      auto colon = s.find(':');
      auto& servers = qos.wire_protocol().builtin.discovery_config.m_DiscoveryServers;
      if (!servers.empty()) {
        servers.front().metatrafficUnicastLocatorList.clear();
        servers.front().metatrafficUnicastLocatorList.push_back(udp_locator(
            s.substr(0, colon),
            colon == std::string::npos ? 11811u
                                       : static_cast<std::uint32_t>(std::stoul(s.substr(colon + 1)))));
      }
    }
  }
  bool uses_shm = false;
  for (const auto& t : qos.transport().user_transports)
    if (std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t))
      uses_shm = true;
  if (uses_shm && qos.wire_protocol().participant_id < 0) {
    // Try a few candidates: two federates starting at once may pick the same one.
    const auto candidates = participant_id_candidates(static_cast<int>(options.domain));
    for (std::size_t i = 0; i < candidates.size() && i < 8 && !participant_; ++i) {
      qos.wire_protocol().participant_id = candidates[i];
      participant_ = factory->create_participant(options.domain, qos);
    }
    qos.wire_protocol().participant_id = -1;
  }
  if (!participant_) participant_ = factory->create_participant(options.domain, qos);
  if (!participant_)
    throw std::runtime_error("cannot create a DDS participant on domain " +
                             std::to_string(options.domain) + " with profile " + options.profile);
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw std::runtime_error("cannot create DDS publisher/subscriber");
}

Participant::~Participant() {
  if (!participant_) return;
  for (auto* w : writers_) publisher_->delete_datawriter(w);
  for (auto* r : readers_) subscriber_->delete_datareader(r);
  participant_->delete_publisher(publisher_);
  participant_->delete_subscriber(subscriber_);
  for (auto& [name, t] : topics_) participant_->delete_topic(t);
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::topic(const std::string& name, const std::string& type_name,
                                const std::function<fdds::TopicDataType*()>& make_type) {
  auto found = topics_.find(name);
  if (found != topics_.end()) return found->second;
  if (!participant_->find_type(type_name).get()) {
    fdds::TypeSupport ts(make_type());
    if (ts.register_type(participant_) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("cannot register DDS type " + type_name);
  }
  auto* t = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw std::runtime_error("cannot create DDS topic " + name);
  topics_[name] = t;
  return t;
}

namespace {

void apply(QosClass cls, fdds::ReliabilityQosPolicy& rel, fdds::DurabilityQosPolicy& dur,
           fdds::HistoryQosPolicy& hist) {
  rel.kind = fdds::RELIABLE_RELIABILITY_QOS;
  rel.max_blocking_time = eprosima::fastrtps::Duration_t(5, 0);
  switch (cls) {
    case QosClass::kData:
    case QosClass::kStream:
      dur.kind = fdds::VOLATILE_DURABILITY_QOS;
      hist.kind = fdds::KEEP_ALL_HISTORY_QOS;
      break;
    case QosClass::kDurableLatest:
      dur.kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
      hist.kind = fdds::KEEP_LAST_HISTORY_QOS;
      hist.depth = 1;
      break;
  }
}

}  // namespace

fdds::DataWriter* Participant::writer(fdds::Topic* topic, QosClass cls,
                                      fdds::DataWriterListener* listener) {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  apply(cls, qos.reliability(), qos.durability(), qos.history());
  qos.data_sharing().off();
  // Fast repair of a lost fragment (loopback/UDP) instead of the 3 s default heartbeat.
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 50'000'000);
  qos.reliable_writer_qos().times.nackResponseDelay = eprosima::fastrtps::Duration_t(0, 0);
  // Nack suppression keeps a just-sent sample from being re-sent on a NACK for this long. Its
  // timer is started per sample on an idle writer; at 0 it fires at once, so every write woke the
  // event thread (one context switch per write). A value of the heartbeat period lets one timer
  // cover many steps' samples; the shared-memory and loopback links do not lose samples, and a
  // real NACK is still answered on the next heartbeat (docs/benchmarks.md "Federation").
  qos.reliable_writer_qos().times.nackSupressionDuration = eprosima::fastrtps::Duration_t(0, 50'000'000);
  qos.resource_limits().max_samples = 50000;
  qos.resource_limits().max_instances = 10;
  qos.resource_limits().max_samples_per_instance = 5000;
  qos.resource_limits().allocated_samples = 64;
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  auto* w = publisher_->create_datawriter(topic, qos, listener,
                                          listener ? fdds::StatusMask::publication_matched()
                                                   : fdds::StatusMask::none());
  if (!w) throw std::runtime_error("cannot create a DDS writer for " + topic->get_name());
  writers_.push_back(w);
  return w;
}

fdds::DataReader* Participant::reader(fdds::Topic* topic, QosClass cls,
                                      fdds::DataReaderListener* listener) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  apply(cls, qos.reliability(), qos.durability(), qos.history());
  qos.data_sharing().off();
  qos.reliable_reader_qos().times.heartbeatResponseDelay = eprosima::fastrtps::Duration_t(0, 0);
  qos.resource_limits().max_samples = 50000;
  qos.resource_limits().max_instances = 10;
  qos.resource_limits().max_samples_per_instance = 5000;
  qos.resource_limits().allocated_samples = 64;
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  auto* r = subscriber_->create_datareader(
      topic, qos, listener,
      fdds::StatusMask::data_available() << fdds::StatusMask::subscription_matched());
  if (!r) throw std::runtime_error("cannot create a DDS reader for " + topic->get_name());
  readers_.push_back(r);
  return r;
}

}  // namespace skyfed::dds
