// TUM trajectories: `timestamp x y z qx qy qz qw` a line, `#` comments (planar: the yaw is
// taken from the quaternion, z is ignored on reading and written as 0).
#pragma once

#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "lanegeo/core/quaternion_yaw.hpp"
#include "lanegeo/core/se2.hpp"

namespace lanegeo::io {

/// One line of a TUM file as written: stamp (s), position (m), orientation quaternion.
/// Kept whole by the DDS replay so the service receives exactly what `lanegeo run` reads.
struct TumRecord {
  double stamp = 0.0;
  double x = 0.0, y = 0.0, z = 0.0;
  double qx = 0.0, qy = 0.0, qz = 0.0, qw = 1.0;
};

/// Reads a whole trajectory (a 1-hour drive at 10 Hz is 36000 poses, ~1 MB). Throws IoError
/// "<file>:<line>: ..." for a bad line: wrong field count, bad or non-finite number,
/// quaternion of zero norm, stamps not strictly increasing.
std::vector<TumRecord> readTumRecords(const std::string& path);
/// readTumRecords, each record as a planar pose (planarPose).
std::vector<core::StampedPose> readTum(const std::string& path);

/// Yaw of a quaternion: the core conversion, shared with the DDS edge.
using core::yawFromQuaternion;
/// The planar pose of a record: x, y and yawFromQuaternion (z is ignored).
core::StampedPose planarPose(const TumRecord& r);
/// The record of a planar pose: z = 0, quaternion (0, 0, sin(yaw/2), cos(yaw/2)).
TumRecord tumRecordOf(const core::StampedPose& pose);

/// Streaming writer: one pose a line, 9 fractional digits for the stamp, 6 for metres.
class TumWriter {
 public:
  explicit TumWriter(const std::string& path);  // throws IoError when it cannot open
  /// Throws IoError on non-finite values and on a stamp not after the previous one.
  void write(const core::StampedPose& pose);
  void close();                                 // flushes; throws IoError on a write error
  ~TumWriter();

  TumWriter(const TumWriter&) = delete;
  TumWriter& operator=(const TumWriter&) = delete;

 private:
  std::string path_;
  std::ofstream out_;
  std::optional<double> last_stamp_;
};

/// Writes a whole trajectory with TumWriter.
void writeTum(const std::string& path, const std::vector<core::StampedPose>& poses);

}  // namespace lanegeo::io
