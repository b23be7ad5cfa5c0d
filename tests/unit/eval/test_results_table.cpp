#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "lanegeo/eval/results_table.hpp"

namespace lanegeo::eval {
namespace {

ResultsTable sampleTable() {
  ResultsTable t;
  t.columns = {"odometry", "self_tuning_cov", "nn"};
  DatasetRow row;
  row.dataset = "town-rural";
  row.length_km = 7.1;
  row.frames = 100;
  MethodSummary odo;
  odo.method = "odometry";
  odo.ate_rmse_m = 2.6126;
  odo.rpe_translation_mean_m = 0.0412;
  odo.rpe_rotation_mean_deg = 0.07;
  odo.coverage = 1.0;
  odo.matched_frames = 100;
  odo.groundtruth_frames = 100;
  odo.lateral_rmse_m = 1.9;
  odo.longitudinal_rmse_m = 1.8;
  odo.longest_lateral_excursion_s = 10.0;
  MethodSummary st = odo;
  st.method = "self_tuning_cov";
  st.ate_rmse_m = 0.0704;
  st.coverage = 0.95;
  st.matched_frames = 95;
  st.run_time_s = 1.5;
  st.lateral_rmse_m = 0.0312;
  st.longitudinal_rmse_m = 0.0626;
  st.longest_lateral_excursion_s = 0.0;
  st.nees_mean = 2.125;
  st.ellipse95_share = 0.947;
  row.methods = {st, odo};  // order of the columns comes from t.columns, not from here
  t.rows.push_back(row);
  return t;
}

TEST(ResultsTable, SummarizeCopiesTheFigures) {
  TrajectoryErrors e;
  e.ate_rmse_m = 1.5;
  e.rpe_translation_mean_m = 0.25;
  e.rpe_rotation_mean_deg = 0.5;
  e.coverage = 0.75;
  e.matched_frames = 3;
  e.groundtruth_frames = 4;
  e.lateral_rmse_m = 0.5;
  e.longitudinal_rmse_m = 1.25;
  e.longest_lateral_excursion_s = 3.5;
  e.nees_mean = 2.5;
  e.ellipse95_share = 0.875;
  const auto m = summarize("dcs", e, 2.0);
  EXPECT_DOUBLE_EQ(m.lateral_rmse_m, 0.5);
  EXPECT_DOUBLE_EQ(m.longitudinal_rmse_m, 1.25);
  EXPECT_DOUBLE_EQ(m.longest_lateral_excursion_s, 3.5);
  EXPECT_DOUBLE_EQ(m.nees_mean, 2.5);
  EXPECT_DOUBLE_EQ(m.ellipse95_share, 0.875);
  EXPECT_EQ(m.method, "dcs");
  EXPECT_DOUBLE_EQ(m.ate_rmse_m, 1.5);
  EXPECT_DOUBLE_EQ(m.coverage, 0.75);
  EXPECT_EQ(m.groundtruth_frames, 4U);
  EXPECT_DOUBLE_EQ(m.run_time_s, 2.0);
}

TEST(ResultsTable, MarkdownHasTheFourTablesInColumnOrder) {
  const std::string md = renderMarkdown(sampleTable());
  EXPECT_NE(md.find("| dataset | odometry | self_tuning_cov | nn |"), std::string::npos);
  EXPECT_NE(md.find("| town-rural | 2.613 | 0.070 | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("| town-rural | 0.041 / 0.070 | 0.041 / 0.070 | - |"), std::string::npos);
  EXPECT_NE(md.find("| town-rural | 100.0 % | 95.0 % | - |"), std::string::npos);
  EXPECT_NE(md.find("| town-rural | n/a | 1.50 | - |"), std::string::npos);
  EXPECT_NE(md.find("| town-rural | 1.900 / 1.800 | 0.031 / 0.063 | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("| town-rural | 10.0 | 0.0 | - |"), std::string::npos) << md;
  // The odometry has no covariance: n/a, not a number.
  EXPECT_NE(md.find("| town-rural | n/a | 2.12 / 94.7 % | - |"), std::string::npos) << md;
}

TEST(ResultsTable, ConsolePutsAteAndRpeSideBySide) {
  const std::string text = renderConsole(sampleTable());
  // The data line of the first block carries both the ATE and the RPE figures.
  const auto pos = text.find("town-rural");
  ASSERT_NE(pos, std::string::npos);
  const std::string line = text.substr(pos, text.find('\n', pos) - pos);
  EXPECT_NE(line.find("2.613"), std::string::npos) << line;
  EXPECT_NE(line.find("|"), std::string::npos);
  EXPECT_NE(line.find("0.041 / 0.070"), std::string::npos);
  EXPECT_NE(text.find("Coverage"), std::string::npos);
  EXPECT_NE(text.find("95.0 %"), std::string::npos);
}

TEST(ResultsTable, JsonCarriesEveryCellAndNullForUnmeasured) {
  const auto j = nlohmann::json::parse(renderJson(sampleTable()));
  EXPECT_EQ(j["columns"].size(), 3U);
  const auto& d = j["datasets"][0];
  EXPECT_EQ(d["name"], "town-rural");
  EXPECT_DOUBLE_EQ(d["length_km"].get<double>(), 7.1);
  EXPECT_DOUBLE_EQ(d["methods"]["self_tuning_cov"]["ate_rmse_m"].get<double>(), 0.0704);
  EXPECT_DOUBLE_EQ(d["methods"]["self_tuning_cov"]["coverage"].get<double>(), 0.95);
  EXPECT_TRUE(d["methods"]["odometry"]["run_time_s"].is_null());
  EXPECT_DOUBLE_EQ(d["methods"]["self_tuning_cov"]["lateral_rmse_m"].get<double>(), 0.0312);
  EXPECT_DOUBLE_EQ(d["methods"]["self_tuning_cov"]["longitudinal_rmse_m"].get<double>(), 0.0626);
  EXPECT_DOUBLE_EQ(d["methods"]["self_tuning_cov"]["longest_lateral_excursion_s"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(d["methods"]["self_tuning_cov"]["nees_mean"].get<double>(), 2.125);
  EXPECT_DOUBLE_EQ(d["methods"]["self_tuning_cov"]["ellipse95_share"].get<double>(), 0.947);
  EXPECT_TRUE(d["methods"]["odometry"]["nees_mean"].is_null());
  EXPECT_FALSE(d["methods"].contains("nn"));
}

TEST(ResultsTable, PathLengthSumsSegments) {
  const std::vector<core::StampedPose> t{{0, {0, 0, 0}}, {1, {3, 4, 0}}, {2, {3, 10, 0}}};
  EXPECT_DOUBLE_EQ(pathLength(t), 11.0);
}

}  // namespace
}  // namespace lanegeo::eval
