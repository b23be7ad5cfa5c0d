// frames.csv: one line per frame of an offline run (FrameRecord), for plotting and
// debugging. Columns (header line first):
//   stamp, has_pose, x_m, y_m, yaw_rad, pseudo_entropy, search_x_m, search_y_m,
//   search_yaw_rad, detections, detection_points, associations, correction_x_m,
//   correction_y_m, correction_yaw_rad, state, processing_time_ms, cov_xx, cov_xy,
//   cov_yy, cov_yawyaw
// cov_*: the pose covariance (FrameRecord::covariance = core::Estimate::covariance, the
// matrix the service publishes on georeferenced_pose), world frame: cov_xx, cov_xy,
// cov_yy in m², cov_yawyaw in rad²; "nan" when the method gave none.
#pragma once

#include <ostream>
#include <vector>

#include "lanegeo/eval/offline_runner.hpp"

namespace lanegeo::eval {

void writeFramesCsvHeader(std::ostream& out);
void writeFramesCsvLine(std::ostream& out, const FrameRecord& record);
/// Header and all lines.
void writeFramesCsv(std::ostream& out, const std::vector<FrameRecord>& records);

}  // namespace lanegeo::eval
