#pragma once
// What the host was doing while a benchmark ran: load average, CPUs, resident memory. Read
// from /proc (Linux); -1 where unknown. Safe from any thread.
namespace heed::app {

double loadAverage();  // 1-minute load average
int onlineCpus();
// Peak (VmHWM) and current (VmRSS) resident set size of this process, MiB.
double peakRssMb();
double currentRssMb();
// Bytes the allocator has handed out and not had back (glibc mallinfo2: arenas + mmapped
// blocks; under ASan / TSan their allocator's own count), MiB: unlike RSS, it falls when memory
// is freed, so it shows a leak; -1 elsewhere.
double heapInUseMb();

}  // namespace heed::app
