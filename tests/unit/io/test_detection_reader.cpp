// detections.jsonl reader: the format document's example, streaming, and a line-numbered
// error for every kind of bad line.
#include <gtest/gtest.h>

#include "io_test_util.hpp"
#include "lanegeo/io/detection_reader.hpp"

namespace lanegeo::io {
namespace {

using core::MarkingType;
using test::ioErrorMessage;
using test::TempDir;
using test::writeFile;

const std::string kFirst =
    R"({"stamp": 1700000000.1, "frame_id": "base_link", "markings": [{"id": 0, "type": "dashed", "points": [[4.1, 1.7], [9.3, 1.8]]}, {"id": 1, "type": "solid",  "points": [[3.0, -1.8], [8.0, -1.9], [13.0, -1.9]]}]})";

TEST(DetectionReader, ReadsTheFormatDocumentsExampleFrameByFrame) {
  TempDir dir;
  const std::string path = writeFile(
      dir.file("detections.jsonl"),
      kFirst + "\n\n" +
          R"({"stamp": 1700000000.2, "markings": []})" "\n" +
          R"({"stamp": 1700000000.3, "markings": [{"points": [[1, 2], [3, 4]], "confidence": 0.25}]})");
  DetectionReader reader(path);
  DetectionFrame frame;
  ASSERT_TRUE(reader.next(frame));
  EXPECT_EQ(reader.lineNumber(), 1U);
  EXPECT_EQ(frame.stamp, 1700000000.1);
  EXPECT_EQ(frame.frame_id, "base_link");
  ASSERT_EQ(frame.markings.size(), 2U);
  EXPECT_EQ(frame.markings[0].type, MarkingType::Dashed);
  EXPECT_EQ(frame.markings[0].points, (core::Polyline2{{4.1, 1.7}, {9.3, 1.8}}));
  EXPECT_EQ(frame.markings[1].type, MarkingType::Solid);
  EXPECT_EQ(frame.markings[1].points.size(), 3U);
  EXPECT_EQ(frame.markings[1].confidence, 1.0F);
  ASSERT_TRUE(reader.next(frame));  // the blank line 2 is skipped
  EXPECT_EQ(reader.lineNumber(), 3U);
  EXPECT_TRUE(frame.markings.empty());  // a frame with nothing seen is valid
  ASSERT_TRUE(reader.next(frame));
  ASSERT_EQ(frame.markings.size(), 1U);
  EXPECT_EQ(frame.markings[0].type, MarkingType::Unknown);  // type is optional
  EXPECT_EQ(frame.markings[0].confidence, 0.25F);
  EXPECT_FALSE(reader.next(frame));
  EXPECT_FALSE(reader.next(frame));
}

TEST(DetectionReader, MissingFileIsAnError) {
  TempDir dir;
  EXPECT_EQ(ioErrorMessage([&] { DetectionReader reader(dir.file("none.jsonl")); }),
            dir.file("none.jsonl") + ": cannot open the file");
}

struct DetectionErrorCase {
  std::string name;
  std::string bad_line;  // becomes line 2, after a valid frame at stamp 1700000000.1
  std::string expected;  // after "<file>:2: "
};

class DetectionReaderErrors : public ::testing::TestWithParam<DetectionErrorCase> {};

TEST_P(DetectionReaderErrors, NameFileLineFieldAndReason) {
  TempDir dir;
  const std::string path =
      writeFile(dir.file("detections.jsonl"), kFirst + "\n" + GetParam().bad_line + "\n");
  DetectionReader reader(path);
  DetectionFrame frame;
  ASSERT_TRUE(reader.next(frame));
  const std::string message = ioErrorMessage([&] { reader.next(frame); });
  EXPECT_EQ(message.substr(0, path.size() + 4), path + ":2: ");
  EXPECT_CONTAINS(message, GetParam().expected);
}

const std::string kOk = R"({"points": [[1, 2], [3, 4]]})";

INSTANTIATE_TEST_SUITE_P(
    Cases, DetectionReaderErrors,
    ::testing::Values(
        DetectionErrorCase{"PointNotNumbers",
                           R"({"stamp": 1700000000.2, "markings": [)" + kOk + ", " + kOk +
                               R"(, {"points": [["a", 1], [2, 3]]}]})",
                           "markings[2].points[0]: expected [x, y] numbers"},
        DetectionErrorCase{"PointWithThreeValues",
                           R"({"stamp": 1700000000.2, "markings": [{"points": [[1, 2], [3, 4, 5]]}]})",
                           "markings[0].points[1]: expected [x, y] numbers"},
        DetectionErrorCase{"NaN", R"({"stamp": 1700000000.2, "markings": [{"points": [[NaN, 2], [3, 4]]}]})",
                           "invalid JSON"},
        DetectionErrorCase{"HugeNumberIsInf",
                           R"({"stamp": 1700000000.2, "markings": [{"points": [[1e999, 2], [3, 4]]}]})",
                           "invalid JSON ([json.exception.out_of_range.406] number overflow"},
        DetectionErrorCase{"OnePoint", R"({"stamp": 1700000000.2, "markings": [{"points": [[1, 2]]}]})",
                           "markings[0].points: a polyline needs at least 2 points"},
        DetectionErrorCase{"StampBackwards", R"({"stamp": 1700000000.0, "markings": []})",
                           "stamp: goes backwards or repeats"},
        DetectionErrorCase{"StampRepeats", R"({"stamp": 1700000000.1, "markings": []})",
                           "stamp: goes backwards or repeats"},
        DetectionErrorCase{"StampMissing", R"({"markings": []})", "stamp: missing or not a number"},
        DetectionErrorCase{"StampInf", R"({"stamp": -1e999, "markings": []})", "number overflow"},
        DetectionErrorCase{"MarkingsMissing", R"({"stamp": 1700000000.2})",
                           "markings: missing or not an array"},
        DetectionErrorCase{"UnknownType",
                           R"({"stamp": 1700000000.2, "markings": [{"type": "zigzag", "points": [[1, 2], [3, 4]]}]})",
                           "markings[0].type: expected solid, dashed or unknown"},
        DetectionErrorCase{"BadConfidence",
                           R"({"stamp": 1700000000.2, "markings": [{"confidence": 2, "points": [[1, 2], [3, 4]]}]})",
                           "markings[0].confidence: expected a number in [0, 1]"},
        DetectionErrorCase{"BadId",
                           R"({"stamp": 1700000000.2, "markings": [{"id": "a", "points": [[1, 2], [3, 4]]}]})",
                           "markings[0].id: expected an integer"},
        DetectionErrorCase{"Truncated", R"({"stamp": 1700000000.2, "markings": [{"points": [[1, 2)",
                           "invalid JSON"},
        DetectionErrorCase{"NotAnObject", "[1, 2]", "expected a JSON object"}),
    [](const ::testing::TestParamInfo<DetectionErrorCase>& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace lanegeo::io
