#pragma once
// CPU time consumed by the calling thread (CLOCK_THREAD_CPUTIME_ID), in milliseconds. Unlike
// wall time it does not grow while the thread waits for a core on a loaded machine, so it is
// the figure to compare between runs. Safe from any thread; 0 if the clock is unavailable.
namespace heed::core {

double threadCpuMs() noexcept;

}  // namespace heed::core
