// TUM trajectories: `timestamp x y z qx qy qz qw` a line, `#` comments (planar: the yaw is
// taken from the quaternion, z is ignored on reading and written as 0).
#pragma once

#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "lanegeo/core/se2.hpp"

namespace lanegeo::io {

/// Reads a whole trajectory (a 1-hour drive at 10 Hz is 36000 poses, ~1 MB). Throws IoError
/// "<file>:<line>: ..." for a bad line: wrong field count, bad or non-finite number,
/// quaternion of zero norm, stamps not strictly increasing.
std::vector<core::StampedPose> readTum(const std::string& path);

/// Yaw (rad) of the rotation given by a quaternion (need not be unit, must be non-zero).
double yawFromQuaternion(double qx, double qy, double qz, double qw);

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
