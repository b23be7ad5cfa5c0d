#include "dds_print.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "lanegeo/dds/convert.hpp"

namespace lanegeo::cli {

std::string localizationStateName(std::uint8_t state) {
  namespace c = lanegeo_msgs::msg::LocalizationStatus_Constants;
  switch (state) {
    case c::INITIALIZING: return "INITIALIZING";
    case c::TRACKING: return "TRACKING";
    case c::DEGRADED: return "DEGRADED";
    case c::LOST: return "LOST";
    default: return "STATE_" + std::to_string(state);
  }
}

namespace {
std::string stampText(const builtin_interfaces::msg::Time& t) {
  std::ostringstream s;
  s << t.sec() << "." << std::setw(9) << std::setfill('0') << t.nanosec();
  return s.str();
}
}  // namespace

std::string formatPose(const PoseMsg& msg) {
  Eigen::Matrix3d cov;
  const core::StampedPose p = dds::fromPoseMsg(msg, &cov);
  std::ostringstream s;
  s << "pose " << stampText(msg.header().stamp()) << " " << msg.header().frame_id() << std::fixed
    << std::setprecision(4) << " x=" << p.pose.x << " y=" << p.pose.y << " yaw=" << p.pose.yaw
    << std::setprecision(3) << " sigma_x=" << std::sqrt(std::max(cov(0, 0), 0.0))
    << " sigma_y=" << std::sqrt(std::max(cov(1, 1), 0.0))
    << " sigma_yaw=" << std::sqrt(std::max(cov(2, 2), 0.0));
  return s.str();
}

std::string formatStatus(const StatusMsg& m) {
  std::ostringstream s;
  s << "status " << stampText(m.header().stamp()) << " " << localizationStateName(m.state());
  if (!m.reason().empty()) s << " (" << m.reason() << ")";
  s << std::fixed << std::setprecision(3) << " entropy=" << m.pseudo_entropy()
    << " search=" << m.search_x_m() << "," << m.search_y_m() << "," << m.search_yaw_rad()
    << " points=" << m.detection_points() << "/" << m.map_points() << " inliers=" << m.inliers()
    << " correction=" << m.correction_x_m() << "," << m.correction_y_m() << ","
    << m.correction_yaw_rad() << " processing_ms=" << m.processing_time_ms()
    << " dropped=" << m.frames_dropped();
  return s.str();
}

std::string formatDiagnostics(const DiagnosticsMsg& msg) {
  std::ostringstream s;
  bool first = true;
  for (const auto& st : msg.status()) {
    if (!first) s << "\n";
    first = false;
    s << "diagnostics " << stampText(msg.header().stamp()) << " " << st.name() << " level="
      << static_cast<int>(st.level()) << " \"" << st.message() << "\"";
    for (const auto& kv : st.values()) s << " " << kv.key() << "=" << kv.value();
  }
  if (first) s << "diagnostics " << stampText(msg.header().stamp()) << " (empty)";
  return s.str();
}

}  // namespace lanegeo::cli
