// A lanegeo-service started as a child process (fork/exec, no shell) and stopped by its
// PID with SIGTERM (SIGKILL after a bounded wait). For `lanegeo bench dds --spawn-service`.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace lanegeo::cli {

class ServiceProcess {
 public:
  /// Starts `executable` with `arguments`; throws std::runtime_error when fork/exec fails.
  /// `log` non-empty: the child's stdout and stderr go to that file (appended).
  ServiceProcess(const std::string& executable, const std::vector<std::string>& arguments,
                 const std::string& log = "");
  ~ServiceProcess();  // stop() if still running
  ServiceProcess(const ServiceProcess&) = delete;
  ServiceProcess& operator=(const ServiceProcess&) = delete;

  pid_t pid() const { return pid_; }
  /// true while the child has not exited (reaps it when it has).
  bool running();
  /// SIGTERM, wait up to `grace`, then SIGKILL. Returns the exit code (128 + signal when
  /// killed by a signal), or -1 when it was already reaped.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(10000));

 private:
  pid_t pid_ = -1;
  int exit_code_ = -1;
};

}  // namespace lanegeo::cli
