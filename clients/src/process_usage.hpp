// What /proc says about a process (Linux): resident memory and CPU time, and the host's
// load average, for `lanegeo bench fleet`.
#pragma once

#include <sys/types.h>

#include <string>

namespace lanegeo::cli {

/// VmRSS of `pid` in MiB (0 when unreadable).
double residentMiB(pid_t pid);
/// User + system CPU time of `pid` in seconds (0 when unreadable).
double cpuSeconds(pid_t pid);
/// The first three fields of /proc/loadavg ("" when unreadable).
std::string loadAverage();

}  // namespace lanegeo::cli
