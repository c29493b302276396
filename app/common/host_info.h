#pragma once
// What the host was doing while a benchmark ran: load average, CPUs, resident memory. Read
// from /proc (Linux); -1 where unknown. Safe from any thread.
namespace heed::app {

double loadAverage();  // 1-minute load average
int onlineCpus();
// Peak (VmHWM) and current (VmRSS) resident set size of this process, MiB.
double peakRssMb();
double currentRssMb();

}  // namespace heed::app
