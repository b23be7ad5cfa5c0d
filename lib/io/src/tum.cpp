#include "lanegeo/io/tum.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "lanegeo/io/io_error.hpp"
#include "parse_number.hpp"

namespace lanegeo::io {

core::StampedPose planarPose(const TumRecord& r) {
  core::StampedPose pose;
  pose.stamp = r.stamp;
  pose.pose = {r.x, r.y, yawFromQuaternion(r.qx, r.qy, r.qz, r.qw)};
  return pose;
}

TumRecord tumRecordOf(const core::StampedPose& pose) {
  TumRecord r;
  r.stamp = pose.stamp;
  r.x = pose.pose.x;
  r.y = pose.pose.y;
  r.qz = std::sin(0.5 * pose.pose.yaw);
  r.qw = std::cos(0.5 * pose.pose.yaw);
  return r;
}

std::vector<core::StampedPose> readTum(const std::string& path) {
  std::vector<core::StampedPose> poses;
  const std::vector<TumRecord> records = readTumRecords(path);
  poses.reserve(records.size());
  for (const TumRecord& r : records) poses.push_back(planarPose(r));
  return poses;
}

std::vector<TumRecord> readTumRecords(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(path, "", "cannot open the file");
  std::vector<TumRecord> poses;
  std::string line;
  std::size_t line_number = 0;
  static const char* const kFields[8] = {"timestamp", "x", "y", "z", "qx", "qy", "qz", "qw"};
  while (std::getline(in, line)) {
    ++line_number;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string field;
    double values[8];
    std::size_t count = 0;
    while (fields >> field) {
      if (count == 8) throw IoError(path, line_number, "", "more than 8 fields");
      const auto value = detail::parseFiniteDouble(field);
      if (!value) {
        throw IoError(path, line_number, kFields[count], "bad or non-finite number '" + field + "'");
      }
      values[count++] = *value;
    }
    if (count == 0) continue;  // blank or comment line
    if (count != 8) {
      throw IoError(path, line_number, "",
                    "expected 8 fields 'timestamp x y z qx qy qz qw', got " + std::to_string(count));
    }
    const double n2 = values[4] * values[4] + values[5] * values[5] + values[6] * values[6] +
                      values[7] * values[7];
    if (!(n2 > 1e-12)) throw IoError(path, line_number, "quaternion", "zero norm");
    if (!poses.empty() && !(values[0] > poses.back().stamp)) {
      throw IoError(path, line_number, "timestamp",
                    "not after the previous line's (stamps must increase)");
    }
    poses.push_back({values[0], values[1], values[2], values[3], values[4], values[5], values[6],
                     values[7]});
  }
  if (in.bad()) throw IoError(path, "", "read error");
  return poses;
}

TumWriter::TumWriter(const std::string& path) : path_(path), out_(path) {
  if (!out_) throw IoError(path, "", "cannot open the file for writing");
  out_ << "# timestamp x y z qx qy qz qw\n";
}

void TumWriter::write(const core::StampedPose& pose) {
  if (!std::isfinite(pose.stamp) || !pose.pose.isFinite()) {
    throw IoError(path_, "pose", "non-finite value");
  }
  if (last_stamp_ && !(pose.stamp > *last_stamp_)) {
    throw IoError(path_, "pose", "stamp " + std::to_string(pose.stamp) +
                                     " not after the previous one (stamps must increase)");
  }
  last_stamp_ = pose.stamp;
  char buffer[160];
  const TumRecord r = tumRecordOf(pose);
  std::snprintf(buffer, sizeof buffer, "%.9f %.6f %.6f 0 0 0 %.9f %.9f\n", r.stamp, r.x, r.y,
                r.qz, r.qw);
  out_ << buffer;
  if (!out_) throw IoError(path_, "", "write error");
}

void TumWriter::close() {
  if (!out_.is_open()) return;
  out_.close();
  if (out_.fail()) throw IoError(path_, "", "write error");
}

TumWriter::~TumWriter() {
  if (out_.is_open()) out_.close();  // errors are reported by close(), never by a destructor
}

void writeTum(const std::string& path, const std::vector<core::StampedPose>& poses) {
  TumWriter writer(path);
  for (const core::StampedPose& pose : poses) writer.write(pose);
  writer.close();
}

}  // namespace lanegeo::io
