// Unit tests of the federate harness: the completeness count (federates/dds/ports.cpp), the key
// hash of the DDS types under concurrent use (federates/dds/types.h), and the thread-id cache
// that serves Fast DDS's gettid calls (federates/dds/thread_id.cpp).
#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <set>
#include <thread>
#include <vector>

#include "dds/federate.h"
#include "dds/local_transport.h"
#include "dds/thread_id.h"
#include "dds/types.h"

namespace {

using skyfed::dds::LocalHub;
using skyfed::dds::LocalTransport;
using skyfed::dds::Ports;
namespace msg = skyfed::msg;

constexpr const char* kTopic = "test.Blob";

msg::SampleHeader header(const std::string& source, std::uint64_t seq) {
  msg::SampleHeader h;
  h.source(source);
  h.incarnation(1);
  h.seq(seq);
  h.valid_ns(static_cast<std::int64_t>(seq) * 10'000'000);
  h.step(seq - 1);
  return h;
}

msg::StepGrant grant_expecting(const std::string& source, std::uint64_t count) {
  msg::StepGrant g;
  msg::WriterCount wc;
  wc.topic(kTopic);
  wc.source(source);
  wc.incarnation(1);
  wc.count(count);
  g.counts().push_back(wc);
  return g;
}

// A Ports with one event input from writer "w", fed sequence numbers by hand.
struct Reader {
  LocalHub hub;
  LocalTransport transport{hub};
  Ports ports{&transport, "reader"};
  Reader() { ports.events<msg::BlobSample>(kTopic); }
  void receive(std::initializer_list<std::uint64_t> seqs) {
    for (std::uint64_t s : seqs) ports.on_received(kTopic, header("w", s));
  }
  // Whether `count` samples of w are complete now (no wait).
  bool complete(std::uint64_t count) {
    return ports.wait_complete(grant_expecting("w", count), 0, nullptr);
  }
  // What the wait for `count` samples says is missing after 1 ms ("" if it was complete).
  std::string missing(std::uint64_t count) {
    std::string why;
    return ports.wait_complete(grant_expecting("w", count), 1'000'000, &why) ? "" : why;
  }
};

TEST(Completeness, AllSamplesFromTheFirstAreComplete) {
  Reader r;
  r.receive({1, 2, 3});
  EXPECT_TRUE(r.complete(3));
  EXPECT_EQ(r.missing(4), "test.Blob from w: have 3 of 4");
}

// A later sample must not stand for a skipped one: before, the highest sequence number counted,
// so a step could run without sample 3 (seen as nondeterministic digests in the blob benchmark).
TEST(Completeness, AGapIsNotCompleteAndIsNamed) {
  Reader r;
  r.receive({1, 2, 4, 5});
  EXPECT_TRUE(r.complete(2));
  EXPECT_EQ(r.missing(5), "test.Blob from w: have 2 of 5 (sample 3 never arrived; later ones did)");
}

TEST(Completeness, AMemberFromTheStartMustHaveTheFirstSample) {
  Reader r;
  r.receive({5, 6});
  EXPECT_EQ(r.missing(6), "test.Blob from w: have 0 of 6 (the first sample heard was 5)");
  // A federate that rejoined late counts from the first sample it heard.
  r.ports.set_late_joiner(true);
  EXPECT_TRUE(r.complete(6));
  EXPECT_FALSE(r.complete(7));
}

TEST(Completeness, DuplicatesDoNotCount) {
  Reader r;
  r.receive({1, 2, 2, 1, 3});
  EXPECT_TRUE(r.complete(3));
  EXPECT_EQ(r.missing(4), "test.Blob from w: have 3 of 4");
}

// The wait returns as soon as the missing sample arrives from another thread.
TEST(Completeness, WaitEndsWhenTheSampleArrives) {
  Reader r;
  r.receive({1});
  std::thread late([&] { r.receive({2}); });
  std::string missing;
  EXPECT_TRUE(r.ports.wait_complete(grant_expecting("w", 2), 10'000'000'000, &missing)) << missing;
  late.join();
}

// Key hashes computed on one type object from two threads at once are those computed alone.
// With fastddsgen's getKey() alone (buffers in the type object) they were not; Fast DDS does call
// it from the writing thread and the receive thread of one participant.
TEST(KeyHash, ConcurrentCallsOnOneTypeObjectGiveTheRightHashes) {
  using PubSub = skyfed::dds::TopicTraits<msg::BlobSample>::PubSub;
  PubSub type;
  std::array<msg::BlobSample, 2> samples;
  samples[0].key("blob/f0");
  samples[1].key("a-rather-longer-federate-name/with-an-instance-of-its-own-42");
  std::array<eprosima::fastrtps::rtps::InstanceHandle_t, 2> expected;
  for (int i = 0; i < 2; ++i) ASSERT_TRUE(type.getKey(&samples[i], &expected[i], false));
  ASSERT_NE(expected[0], expected[1]);
  std::atomic<int> wrong{0};
  auto hammer = [&](int i) {
    for (int n = 0; n < 100'000; ++n) {
      eprosima::fastrtps::rtps::InstanceHandle_t h;
      type.getKey(&samples[i], &h, false);
      if (h != expected[i]) ++wrong;
    }
  };
  std::thread a(hammer, 0), b(hammer, 1);
  a.join();
  b.join();
  EXPECT_EQ(wrong.load(), 0);
}

TEST(ThreadId, EachThreadGetsItsOwnKernelId) {
  EXPECT_EQ(skyfed::dds::cached_thread_id(), static_cast<long>(::gettid()));
  EXPECT_EQ(skyfed::dds::cached_thread_id(), static_cast<long>(::getpid()));  // main thread
  std::vector<long> cached(4), kernel(4), via_syscall(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] {
      cached[i] = skyfed::dds::cached_thread_id();
      kernel[i] = ::gettid();
      via_syscall[i] = ::syscall(SYS_gettid);  // what Fast DDS calls
    });
  for (auto& t : threads) t.join();
  std::set<long> distinct;
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(cached[i], kernel[i]);
    EXPECT_EQ(via_syscall[i], kernel[i]);
    distinct.insert(cached[i]);
  }
  EXPECT_EQ(distinct.size(), 4u);
  EXPECT_EQ(distinct.count(::gettid()), 0u);
}

// After fork() the child's thread has a new id; the cache must not keep the parent's.
TEST(ThreadId, AForkedChildSeesItsOwnId) {
  const long parent = ::syscall(SYS_gettid);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const long mine = ::syscall(SYS_gettid);
    ::_exit(mine == static_cast<long>(::getpid()) && mine != parent ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

// Every other system call goes through unchanged, arguments included.
TEST(ThreadId, OtherSystemCallsPassThrough) {
  EXPECT_EQ(::syscall(SYS_getpid), static_cast<long>(::getpid()));
  int fds[2];
  ASSERT_EQ(::syscall(SYS_pipe2, fds, 0), 0);
  const char text[] = "skyfed";
  EXPECT_EQ(::syscall(SYS_write, fds[1], text, sizeof text), static_cast<long>(sizeof text));
  char back[sizeof text] = {};
  EXPECT_EQ(::syscall(SYS_read, fds[0], back, sizeof back), static_cast<long>(sizeof back));
  EXPECT_STREQ(back, text);
  EXPECT_EQ(::syscall(SYS_close, fds[0]), 0);
  EXPECT_EQ(::syscall(SYS_close, fds[1]), 0);
  errno = 0;
  EXPECT_EQ(::syscall(SYS_close, -1), -1);
  EXPECT_EQ(errno, EBADF);
}

}  // namespace
