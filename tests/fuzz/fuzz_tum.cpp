// libFuzzer target: the TUM trajectory reader, io::readTumRecords and the planar poses
// of io::readTum. Oracle: finite, strictly increasing stamps and finite poses.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_support.hpp"
#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/tum.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lanegeo::io;
  const std::string& path = lanegeo::fuzz::writeScratch("odometry.tum", data, size);
  try {
    const auto records = readTumRecords(path);
    for (std::size_t i = 0; i < records.size(); ++i) {
      if (!std::isfinite(records[i].stamp) || (i > 0 && !(records[i].stamp > records[i - 1].stamp))) std::abort();
      const lanegeo::core::StampedPose pose = planarPose(records[i]);
      if (!pose.pose.isFinite()) std::abort();
    }
  } catch (const IoError&) {
  }
  return 0;
}
