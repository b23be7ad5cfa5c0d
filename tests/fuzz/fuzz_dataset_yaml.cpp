// libFuzzer target: dataset.yaml, io::readDatasetInfo. A file name it accepts must stay
// inside the dataset directory (validateDatasetFileName): checked here as the oracle.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"
#include "lanegeo/io/dataset_info.hpp"
#include "lanegeo/io/io_error.hpp"

namespace {

void requireInside(const std::string& name) {
  if (name.empty() || name.front() == '/') std::abort();
  std::size_t start = 0;
  while (start <= name.size()) {  // bounded by the name's length
    const std::size_t end = std::min(name.find('/', start), name.size());
    if (name.compare(start, end - start, "..") == 0 && end - start == 2) std::abort();
    start = end + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lanegeo::io;
  const std::string& path = lanegeo::fuzz::writeScratch("dataset.yaml", data, size);
  try {
    const DatasetInfo info = readDatasetInfo(path);
    requireInside(info.map);
    requireInside(info.odometry);
    requireInside(info.detections);
    if (info.groundtruth) requireInside(*info.groundtruth);
    if (!(info.frame_rate_hz > 0.0)) std::abort();
  } catch (const IoError&) {
  }
  return 0;
}
