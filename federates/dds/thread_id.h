// The calling thread's kernel id, asked of the kernel once per thread (thread_id.cpp explains
// why the harness also serves Fast DDS's gettid calls from this cache).
#pragma once

namespace skyfed::dds {

long cached_thread_id();

}  // namespace skyfed::dds
