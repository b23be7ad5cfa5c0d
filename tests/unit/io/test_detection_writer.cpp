// detections.jsonl writer: what it writes reads back identically; bad frames are refused.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "io_test_util.hpp"
#include "lanegeo/io/detection_reader.hpp"
#include "lanegeo/io/detection_writer.hpp"

namespace lanegeo::io {
namespace {

using core::MarkingType;
using test::ioErrorMessage;
using test::TempDir;

TEST(DetectionWriter, FramesReadBackBitIdentical) {
  TempDir dir;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 3.0);
  std::vector<DetectionFrame> frames;
  for (int i = 0; i < 200; ++i) {
    DetectionFrame frame;
    frame.stamp = 1700000000.0 + 0.1 * i + 1e-7;
    frame.frame_id = i == 3 ? "cam \"front\"" : "base_link";  // quotes are escaped
    for (int m = 0; m < i % 4; ++m) {
      core::DetectedMarking marking;
      marking.type = static_cast<MarkingType>(m % 3);
      marking.confidence = m == 2 ? 0.7F : 1.0F;
      for (int k = 0; k < 2 + m; ++k) marking.points.emplace_back(noise(rng), noise(rng));
      frame.markings.push_back(marking);
    }
    frames.push_back(frame);
  }
  {
    DetectionWriter writer(dir.file("d.jsonl"));
    for (const auto& frame : frames) writer.write(frame);
    writer.close();
  }
  DetectionReader reader(dir.file("d.jsonl"));
  DetectionFrame back;
  for (const auto& frame : frames) {
    ASSERT_TRUE(reader.next(back));
    EXPECT_EQ(back.stamp, frame.stamp);
    EXPECT_EQ(back.frame_id, frame.frame_id);
    ASSERT_EQ(back.markings.size(), frame.markings.size());
    for (std::size_t m = 0; m < frame.markings.size(); ++m) {
      EXPECT_EQ(back.markings[m].type, frame.markings[m].type);
      EXPECT_EQ(back.markings[m].confidence, frame.markings[m].confidence);
      EXPECT_EQ(back.markings[m].points, frame.markings[m].points);
    }
  }
  EXPECT_FALSE(reader.next(back));
  std::ifstream in(dir.file("d.jsonl"));
  std::string first;
  std::getline(in, first);
  // 1700000000 + 1e-7 rounds to the double 1700000000 (half an ulp there is 1.2e-7); fixed
  // notation, not "1.7e+09".
  EXPECT_EQ(first, R"({"stamp": 1700000000, "frame_id": "base_link", "markings": []})");
}

TEST(DetectionWriter, RefusesFramesThatWouldNotReadBack) {
  TempDir dir;
  DetectionWriter writer(dir.file("d.jsonl"));
  DetectionFrame ok;
  ok.stamp = 5.0;
  writer.write(ok);
  EXPECT_CONTAINS(ioErrorMessage([&] { writer.write(ok); }), "frame 1: stamp not after the previous frame's");
  DetectionFrame one_point;
  one_point.stamp = 6.0;
  one_point.markings.push_back({MarkingType::Solid, 1.0F, {{1.0, 2.0}}});
  EXPECT_CONTAINS(ioErrorMessage([&] { writer.write(one_point); }),
                  "frame 1 markings[0]: polyline with fewer than 2 points");
  DetectionFrame not_finite = one_point;
  not_finite.markings[0].points.emplace_back(std::nan(""), 0.0);
  EXPECT_CONTAINS(ioErrorMessage([&] { writer.write(not_finite); }), "markings[0]: non-finite point");
  writer.close();
  EXPECT_CONTAINS(ioErrorMessage([&] { DetectionWriter w(dir.file("no/d.jsonl")); }),
                  "cannot open the file for writing");
}

}  // namespace
}  // namespace lanegeo::io
