#include "lanegeo/eval/frame_log.hpp"

#include <cmath>
#include <cstdio>

namespace lanegeo::eval {
namespace {

void field(std::ostream& out, double v, const char* format) {
  if (!std::isfinite(v)) {
    out << "nan";
    return;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  out << buf;
}

}  // namespace

void writeFramesCsvHeader(std::ostream& out) {
  out << "stamp,has_pose,x_m,y_m,yaw_rad,pseudo_entropy,search_x_m,search_y_m,"
         "search_yaw_rad,detections,detection_points,associations,correction_x_m,"
         "correction_y_m,correction_yaw_rad,state,processing_time_ms,cov_xx,cov_xy,cov_yy,"
         "cov_yawyaw\n";
}

void writeFramesCsvLine(std::ostream& out, const FrameRecord& r) {
  field(out, r.stamp, "%.6f");
  out << ',' << (r.has_pose ? 1 : 0) << ',';
  field(out, r.pose.x, "%.4f");
  out << ',';
  field(out, r.pose.y, "%.4f");
  out << ',';
  field(out, r.pose.yaw, "%.6f");
  out << ',';
  field(out, r.pseudo_entropy, "%.6f");
  out << ',';
  field(out, r.search_area.x, "%.4f");
  out << ',';
  field(out, r.search_area.y, "%.4f");
  out << ',';
  field(out, r.search_area.yaw, "%.6f");
  out << ',' << r.detections << ',' << r.detection_points << ',' << r.associations << ',';
  field(out, r.correction.x, "%.4f");
  out << ',';
  field(out, r.correction.y, "%.4f");
  out << ',';
  field(out, r.correction.yaw, "%.6f");
  // The state is a bare identifier; quote it anyway should it ever hold a comma.
  out << ",\"" << r.state << "\",";
  field(out, r.processing_time_ms, "%.3f");
  // Covariances span 1e-6 to 1e2: significant digits, not decimals.
  for (const double v : {r.covariance(0, 0), r.covariance(0, 1), r.covariance(1, 1), r.covariance(2, 2)}) {
    out << ',';
    field(out, v, "%.9g");
  }
  out << '\n';
}

void writeFramesCsv(std::ostream& out, const std::vector<FrameRecord>& records) {
  writeFramesCsvHeader(out);
  for (const auto& r : records) writeFramesCsvLine(out, r);
}

}  // namespace lanegeo::eval
