// libFuzzer target: the streaming detections.jsonl reader, io::DetectionReader, every frame
// to the end of the input. Oracle: the frames it returns keep the documented promises
// (finite increasing stamps, polylines of >= 2 finite points).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>

#include "fuzz_support.hpp"
#include "lanegeo/io/detection_reader.hpp"
#include "lanegeo/io/io_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lanegeo::io;
  const std::string& path = lanegeo::fuzz::writeScratch("detections.jsonl", data, size);
  try {
    DetectionReader reader(path);
    DetectionFrame frame;
    std::optional<double> last;
    while (reader.next(frame)) {  // bounded by the input's lines
      if (!std::isfinite(frame.stamp) || (last && !(frame.stamp > *last))) std::abort();
      last = frame.stamp;
      for (const auto& m : frame.markings) {
        if (m.points.size() < 2) std::abort();
        for (const auto& p : m.points) {
          if (!p.allFinite()) std::abort();
        }
      }
    }
  } catch (const IoError&) {
  }
  return 0;
}
