// A per-thread cache of gettid() for the Fast DDS library of Debian 12.
//
// Debian builds libfastrtps 2.9.1 without NDEBUG. Its sources then define SHOULD_DEBUG_LINUX
// and check in assert()s of the reliable reader (WriterProxy) that the calling thread owns the
// reader's mutex, comparing the mutex owner with `syscall(__NR_gettid)`: a system call on
// every such check. In the all-to-all benchmark with six federate processes that was about 600
// system calls per step (strace -c), each about 1 µs on this 2-core VM: a third of the CPU time
// of the federation (docs/benchmarks.md "Federation").
//
// A thread's id does not change while it lives, so it is asked of the kernel once per thread
// and kept: this file defines `syscall` in the executable, which the dynamic linker then binds
// for libfastrtps ahead of libc's. Every other system call number is passed to libc's
// `syscall` unchanged. After fork() the child's threads have new ids: a generation counter
// bumped in the child (pthread_atfork) makes every thread ask again.
#include "dds/thread_id.h"

#include <dlfcn.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdarg>

namespace {

using SyscallFn = long (*)(long, ...);

std::atomic<SyscallFn> libc_syscall{nullptr};
std::atomic<unsigned> fork_generation{1};

SyscallFn real_syscall() {
  SyscallFn fn = libc_syscall.load(std::memory_order_acquire);
  if (!fn) {
    fn = reinterpret_cast<SyscallFn>(dlsym(RTLD_NEXT, "syscall"));
    libc_syscall.store(fn, std::memory_order_release);
  }
  return fn;
}

long kernel_gettid() { return static_cast<long>(::gettid()); }

void after_fork_in_child() { fork_generation.fetch_add(1, std::memory_order_relaxed); }

[[gnu::constructor]] void install() {
  real_syscall();
  pthread_atfork(nullptr, nullptr, after_fork_in_child);
}

}  // namespace

namespace skyfed::dds {

long cached_thread_id() {
  thread_local long tid = 0;
  thread_local unsigned generation = 0;
  const unsigned now = fork_generation.load(std::memory_order_relaxed);
  if (generation != now || tid == 0) {
    tid = kernel_gettid();
    generation = now;
  }
  return tid;
}

}  // namespace skyfed::dds

#if defined(__linux__) && (defined(__x86_64__) || defined(__aarch64__))
// The variadic arguments are read as six longs, as libc's own syscall() reads its six argument
// registers whether the caller passed them or not; the unused ones are ignored by the kernel.
extern "C" long syscall(long number, ...) noexcept {
  if (number == SYS_gettid) return skyfed::dds::cached_thread_id();
  va_list ap;
  va_start(ap, number);
  const long a1 = va_arg(ap, long), a2 = va_arg(ap, long), a3 = va_arg(ap, long);
  const long a4 = va_arg(ap, long), a5 = va_arg(ap, long), a6 = va_arg(ap, long);
  va_end(ap);
  SyscallFn fn = real_syscall();
  if (!fn) {
    errno = ENOSYS;
    return -1;
  }
  return fn(number, a1, a2, a3, a4, a5, a6);
}
#endif
