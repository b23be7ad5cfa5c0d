// TUM trajectories: yaw from quaternions, streaming writer, read-back, line-numbered errors.
#include <gtest/gtest.h>

#include <cmath>

#include "io_test_util.hpp"
#include "lanegeo/io/tum.hpp"

namespace lanegeo::io {
namespace {

using test::ioErrorMessage;
using test::TempDir;
using test::writeFile;

constexpr double kPi = 3.14159265358979323846;

TEST(Tum, YawFromQuaternion) {
  // A rotation by theta about z is (0, 0, sin(theta/2), cos(theta/2)).
  for (const double theta : {0.0, 0.3, -1.2, 3.0, kPi / 2.0}) {
    EXPECT_NEAR(yawFromQuaternion(0, 0, std::sin(theta / 2), std::cos(theta / 2)), theta, 1e-12);
  }
  EXPECT_NEAR(yawFromQuaternion(0, 0, 2.0, 2.0), kPi / 2.0, 1e-12);  // not normalised
  // Roll of 90 deg about x, then yaw 30 deg: q = qz(30) * qx(90); the yaw stays 30 deg.
  const double c = std::cos(kPi / 12), s = std::sin(kPi / 12), r = std::sqrt(0.5);
  EXPECT_NEAR(yawFromQuaternion(c * r, s * r, s * r, c * r), kPi / 6.0, 1e-12);
}

TEST(Tum, YawOfHugeAndTinyQuaternionsIsTheirRatiosYaw) {
  // Squares of 1e200 overflow, of 1e-200 underflow: the yaw came out NaN (tests/fuzz).
  // (0, 0, s, s) is 90 deg whatever s; (0, 0, 1e200, 1) is 180 deg less 2e-200 rad.
  EXPECT_NEAR(yawFromQuaternion(0, 0, 1e200, 1e200), kPi / 2.0, 1e-12);
  EXPECT_NEAR(yawFromQuaternion(0, 0, 1e-200, 1e-200), kPi / 2.0, 1e-12);
  EXPECT_NEAR(std::abs(yawFromQuaternion(0, 0, 1e200, 1.0)), kPi, 1e-12);
  TempDir dir;
  const auto poses = readTum(writeFile(dir.file("q.tum"), "1.0 0 0 0 0 0 1e200 1\n"));
  ASSERT_EQ(poses.size(), 1U);
  EXPECT_NEAR(std::abs(poses[0].pose.yaw), kPi, 1e-12);
}

TEST(Tum, ReadsCommentsBlankLinesAndPoses) {
  TempDir dir;
  const std::string path = writeFile(dir.file("t.tum"),
                                     "# timestamp x y z qx qy qz qw\n"
                                     "\n"
                                     "1700000000.100000 1.5 -2.25 0.3 0 0 0 1  # start\n"
                                     "1700000000.200000 2.5 -2.25 0 0 0 1 0\n");
  const auto poses = readTum(path);
  ASSERT_EQ(poses.size(), 2U);
  EXPECT_EQ(poses[0].stamp, 1700000000.1);
  EXPECT_EQ(poses[0].pose.x, 1.5);
  EXPECT_EQ(poses[0].pose.y, -2.25);
  EXPECT_EQ(poses[0].pose.yaw, 0.0);
  EXPECT_NEAR(std::abs(poses[1].pose.yaw), kPi, 1e-12);
}

TEST(Tum, RecordsKeepEveryFieldAsWrittenAndGiveTheSamePlanarPoses) {
  TempDir dir;
  const std::string path = writeFile(dir.file("t.tum"),
                                     "12.300000000 1.5 -2.25 0.3 0.1 0.2 0.3 0.9\n"
                                     "12.400000000 2.5 -2.25 0 0 0 -1 0\n");
  const auto records = readTumRecords(path);
  ASSERT_EQ(records.size(), 2U);
  const TumRecord& r = records[0];
  EXPECT_EQ(r.stamp, 12.3);
  EXPECT_EQ(r.x, 1.5);
  EXPECT_EQ(r.y, -2.25);
  EXPECT_EQ(r.z, 0.3);
  EXPECT_EQ(r.qx, 0.1);
  EXPECT_EQ(r.qy, 0.2);
  EXPECT_EQ(r.qz, 0.3);
  EXPECT_EQ(r.qw, 0.9);
  const auto poses = readTum(path);
  ASSERT_EQ(poses.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(planarPose(records[i]).pose.yaw, poses[i].pose.yaw);
    EXPECT_EQ(planarPose(records[i]).stamp, poses[i].stamp);
  }
  // (0, 0, -1, 0) is a half turn: atan2(-0, -1) = -pi, reported as +pi (range (-pi, pi]).
  EXPECT_EQ(poses[1].pose.yaw, kPi);
  // tumRecordOf writes the half-angle quaternion of the yaw, z = 0.
  const TumRecord w = tumRecordOf({5.0, {1.0, 2.0, kPi / 3.0}});
  EXPECT_EQ(w.z, 0.0);
  EXPECT_NEAR(w.qz, 0.5, 1e-15);
  EXPECT_NEAR(w.qw, std::sqrt(3.0) / 2.0, 1e-15);
}

TEST(Tum, WriterRoundTrip) {
  TempDir dir;
  std::vector<core::StampedPose> poses;
  for (int i = 0; i < 50; ++i) {
    poses.push_back({1700000000.0 + 0.1 * i, {1000.0 + 0.37 * i, -5800.0 - 0.11 * i, -3.1 + 0.13 * i}});
  }
  writeTum(dir.file("w.tum"), poses);
  const auto back = readTum(dir.file("w.tum"));
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR(back[i].stamp, poses[i].stamp, 1e-9);
    EXPECT_NEAR(back[i].pose.x, poses[i].pose.x, 1e-6);
    EXPECT_NEAR(back[i].pose.y, poses[i].pose.y, 1e-6);
    EXPECT_NEAR(core::normalizeAngle(back[i].pose.yaw - poses[i].pose.yaw), 0.0, 1e-8);
  }
}

TEST(Tum, WriterRefusesWhatCouldNotReadBack) {
  TempDir dir;
  TumWriter writer(dir.file("w.tum"));
  writer.write({1.0, {0, 0, 0}});
  EXPECT_CONTAINS(ioErrorMessage([&] { writer.write({1.0, {1, 0, 0}}); }), "not after the previous one");
  EXPECT_CONTAINS(ioErrorMessage([&] { writer.write({2.0, {std::nan(""), 0, 0}}); }), "non-finite value");
  writer.close();
  EXPECT_CONTAINS(ioErrorMessage([&] { TumWriter w(dir.file("no/dir.tum")); }),
                  "cannot open the file for writing");
}

struct TumErrorCase {
  std::string name;
  std::string bad_line;
  std::string expected;  // after "<file>:3: "
};

class TumErrors : public ::testing::TestWithParam<TumErrorCase> {};

TEST_P(TumErrors, NameFileLineAndReason) {
  TempDir dir;
  const std::string path = writeFile(dir.file("bad.tum"), "# header\n10.0 0 0 0 0 0 0 1\n" +
                                                              GetParam().bad_line + "\n");
  EXPECT_EQ(ioErrorMessage([&] { readTum(path); }), path + ":3: " + GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TumErrors,
    ::testing::Values(
        TumErrorCase{"TooFewFields", "10.1 0 0 0 0 0 1",
                     "expected 8 fields 'timestamp x y z qx qy qz qw', got 7"},
        TumErrorCase{"TooManyFields", "10.1 0 0 0 0 0 0 1 5", "more than 8 fields"},
        TumErrorCase{"BadNumber", "10.1 0 1,5 0 0 0 0 1", "y: bad or non-finite number '1,5'"},
        TumErrorCase{"NaN", "10.1 nan 0 0 0 0 0 1", "x: bad or non-finite number 'nan'"},
        TumErrorCase{"Inf", "10.1 0 0 0 0 0 inf 1", "qz: bad or non-finite number 'inf'"},
        TumErrorCase{"ZeroQuaternion", "10.1 0 0 0 0 0 0 0", "quaternion: zero norm"},
        TumErrorCase{"StampBackwards", "9.9 0 0 0 0 0 0 1",
                     "timestamp: not after the previous line's (stamps must increase)"}),
    [](const ::testing::TestParamInfo<TumErrorCase>& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace lanegeo::io
