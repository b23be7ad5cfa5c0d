#include <gtest/gtest.h>

#include <cmath>
#include <pugixml.hpp>
#include <sstream>
#include <stdexcept>

#include "lanegeo/eval/rpe_entropy_svg.hpp"
#include "lanegeo/eval/trajectory_svg.hpp"

namespace lanegeo::eval {
namespace {

std::vector<double> numbers(const std::string& s) {
  std::istringstream is(s);
  std::vector<double> v;
  double x;
  while (is >> x) v.push_back(x);
  return v;
}

TrajectoryPlot samplePlot() {
  TrajectoryPlot plot;
  plot.title = "drive <1> & co";
  core::MapMarking m;
  m.type = core::MarkingType::Dashed;
  m.points = {{0.0, 2.0}, {100.0, 2.0}};
  core::MapMarking far;  // entirely outside the drive's extent: not drawn
  far.points = {{5000.0, 5000.0}, {5100.0, 5000.0}};
  plot.markings = {m, far};
  plot.trajectories.push_back({"ground truth", "#000", {{0, {0, 0, 0}}, {1, {100, 50, 0}}}});
  plot.trajectories.push_back({"odometry", "#d62728", {{0, {1, 1, 0}}, {1, {101, 51, 0}}}});
  return plot;
}

TEST(TrajectorySvg, IsWellFormedWithAViewBoxInMetresAndNorthUp) {
  const std::string svg = renderTrajectorySvg(samplePlot());
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg.c_str())) << svg;
  const auto root = doc.child("svg");
  ASSERT_TRUE(root);
  // Extent of the trajectories (0..101, 0..51) plus the 20 m margin; SVG y = −north.
  const auto vb = numbers(root.attribute("viewBox").value());
  ASSERT_EQ(vb.size(), 4U);
  EXPECT_DOUBLE_EQ(vb[0], -20.0);
  EXPECT_DOUBLE_EQ(vb[1], -71.0);
  EXPECT_DOUBLE_EQ(vb[2], 141.0);
  EXPECT_DOUBLE_EQ(vb[3], 91.0);
  EXPECT_NEAR(root.attribute("height").as_double(), 1200.0 * 91.0 / 141.0, 1.0);
  // The ground truth ends 50 m north: drawn at SVG y = −50 (above the start).
  const auto gt = root.find_child_by_attribute("g", "id", "traj-ground-truth");
  ASSERT_TRUE(gt);
  EXPECT_EQ(std::string(gt.child("polyline").attribute("points").value()),
            "0.00,-0.00 100.00,-50.00 ");
  // One map marking drawn, the far one clipped away.
  const auto map = root.find_child_by_attribute("g", "id", "map");
  EXPECT_EQ(std::distance(map.children("polyline").begin(), map.children("polyline").end()), 1);
  EXPECT_EQ(std::string(root.child("title").text().get()), "drive <1> & co");
}

TEST(TrajectorySvg, BreaksLinesAtTimeGapsAndRejectsEmptyPlots) {
  TrajectoryPlot plot;
  plot.trajectories.push_back(
      {"est", "blue", {{0, {0, 0, 0}}, {0.1, {1, 0, 0}}, {5, {2, 0, 0}}, {5.1, {3, 0, 0}}}});
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(renderTrajectorySvg(plot).c_str()));
  const auto g = doc.child("svg").find_child_by_attribute("g", "id", "traj-est");
  EXPECT_EQ(std::distance(g.children("polyline").begin(), g.children("polyline").end()), 2);
  EXPECT_THROW(renderTrajectorySvg(TrajectoryPlot{}), std::invalid_argument);
}

TEST(TrajectorySvg, ALongStraightDriveKeepsRoomForTheLegend) {
  TrajectoryPlot plot;
  plot.trajectories.push_back({"est", "blue", {{0, {0, 0, 0}}, {1, {100, 0, 0}}}});
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(renderTrajectorySvg(plot).c_str()));
  // 140 m x 40 m with the margins; the height grows to half the width, centred.
  const auto vb = numbers(doc.child("svg").attribute("viewBox").value());
  ASSERT_EQ(vb.size(), 4U);
  EXPECT_DOUBLE_EQ(vb[0], -20.0);
  EXPECT_DOUBLE_EQ(vb[1], -35.0);
  EXPECT_DOUBLE_EQ(vb[2], 140.0);
  EXPECT_DOUBLE_EQ(vb[3], 70.0);
}

TEST(RpeEntropySvg, PearsonCorrelationIgnoresMissingValues) {
  EXPECT_NEAR(pearsonCorrelation({1, 2, 3, std::nan("")}, {2, 4, 6, 100}), 1.0, 1e-12);
  EXPECT_NEAR(pearsonCorrelation({1, 2, 3}, {3, 2, 1}), -1.0, 1e-12);
  EXPECT_TRUE(std::isnan(pearsonCorrelation({1, 1, 1}, {1, 2, 3})));
}

TEST(RpeEntropySvg, IsWellFormedWithBothPanelsAndLegend) {
  RpeEntropyPlot plot;
  plot.title = "town-rural";
  plot.stamps_s = {0.0, 0.1, 0.2, 0.3};
  plot.pseudo_entropy = {0.0, -2.0, -4.0, 0.0};
  plot.series.push_back({"dcsac", "#d62728", {std::nan(""), 1.0, 2.0, 0.0}});
  const std::string svg = renderRpeEntropySvg(plot);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg.c_str())) << svg;
  const auto root = doc.child("svg");
  const auto vb = numbers(root.attribute("viewBox").value());
  ASSERT_EQ(vb.size(), 4U);
  EXPECT_DOUBLE_EQ(vb[2], 1200.0);
  EXPECT_EQ(std::distance(root.children("polyline").begin(), root.children("polyline").end()),
            2);  // S curve + one RPE curve
  EXPECT_NE(svg.find("dcsac (corr. with -S: 1.00)"), std::string::npos);
  plot.series[0].rpe_translation_m.pop_back();
  EXPECT_THROW(renderRpeEntropySvg(plot), std::invalid_argument);
}

}  // namespace
}  // namespace lanegeo::eval
