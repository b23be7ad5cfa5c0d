// One-line renderings of what the service publishes, for `lanegeo echo` and `status`.
#pragma once

#include <cstdint>
#include <string>

#include "dds_service_link.hpp"

namespace lanegeo::cli {

/// "INITIALIZING", "TRACKING", "DEGRADED", "LOST" ("STATE_<n>" for another value).
std::string localizationStateName(std::uint8_t state);

std::string formatPose(const PoseMsg& msg);
std::string formatStatus(const StatusMsg& msg);
/// One line per DiagnosticStatus: "name level message key=value ...".
std::string formatDiagnostics(const DiagnosticsMsg& msg);

}  // namespace lanegeo::cli
