// Localizer parameters from YAML: overrides, presets, and errors naming key and line.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <fstream>
#include <set>

#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/localizer_config_yaml.hpp"

namespace {

using lanegeo::io::IoError;
using lanegeo::io::localizerConfigFromYaml;

lanegeo::core::LocalizerConfig fromText(const std::string& text, const std::string& preset = "") {
  return localizerConfigFromYaml(YAML::Load(text)["localizer"], "test.yaml", preset);
}

std::string errorOf(const std::string& text) {
  try {
    fromText(text);
  } catch (const IoError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LocalizerConfigYaml, EmptySectionGivesTheFullMethodDefaults) {
  const auto c = fromText("localizer: {}");
  const auto d = lanegeo::core::presetConfig("self_tuning_cov");
  EXPECT_EQ(c.preset, "self_tuning_cov");
  EXPECT_EQ(c.dcsac.search_x_m, d.dcsac.search_x_m);
  EXPECT_EQ(c.covariance.enabled, d.covariance.enabled);
  EXPECT_EQ(c.graph.window_frames, d.graph.window_frames);
}

TEST(LocalizerConfigYaml, KeysOverrideTheChosenPreset) {
  const auto c = fromText(
      "localizer:\n  preset: nn\n  dcsac:\n    inlier_threshold_m: 0.45\n"
      "  graph: {window_frames: 7, robust_loss: gnc_tls, point_to_line: false}\n");
  EXPECT_EQ(c.preset, "nn");
  EXPECT_EQ(c.dcsac.search_x_m, lanegeo::core::presetConfig("nn").dcsac.search_x_m);
  EXPECT_EQ(c.dcsac.inlier_threshold_m, 0.45);
  EXPECT_EQ(c.graph.window_frames, 7U);
  EXPECT_EQ(c.graph.robust_loss, lanegeo::core::RobustLoss::GncTls);
  EXPECT_FALSE(c.graph.point_to_line);
}

TEST(LocalizerConfigYaml, PresetOverrideWinsOverTheFile) {
  EXPECT_EQ(fromText("localizer: {preset: nn}", "dcsac").preset, "dcsac");
}

TEST(LocalizerConfigYaml, UnknownKeyIsNamedWithItsLine) {
  const std::string e = errorOf("localizer:\n  dcsac:\n    search_z_m: 1.0\n");
  EXPECT_NE(e.find("test.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("localizer.dcsac.search_z_m"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown parameter"), std::string::npos) << e;
}

TEST(LocalizerConfigYaml, WrongTypesAreNamed) {
  EXPECT_NE(errorOf("localizer: {graph: {window_frames: -3}}").find("graph.window_frames"),
            std::string::npos);
  EXPECT_NE(errorOf("localizer: {dcsac: {search_x_m: wide}}").find("expected a number"),
            std::string::npos);
  EXPECT_NE(errorOf("localizer: {covariance: {enabled: maybe}}").find("true or false"),
            std::string::npos);
  EXPECT_NE(errorOf("localizer: {dcsac: {search_x_m: .nan}}").find("finite"), std::string::npos);
  EXPECT_NE(errorOf("localizer: {graph: {robust_loss: cauchy}}").find("gnc_tls"),
            std::string::npos);
  EXPECT_NE(errorOf("localizer: {graph: {solver: lapack}}").find("dense_lm or ceres"), std::string::npos);
}

TEST(LocalizerConfigYaml, WindowSolverIsChosenByName) {
  EXPECT_EQ(fromText("localizer: {graph: {solver: ceres}}").graph.solver, lanegeo::core::WindowSolver::Ceres);
  EXPECT_EQ(fromText("localizer: {graph: {solver: dense_lm}}").graph.solver, lanegeo::core::WindowSolver::DenseLm);
  EXPECT_EQ(fromText("localizer: {preset: nn}").graph.solver, lanegeo::core::WindowSolver::DenseLm);  // the default
}

TEST(LocalizerConfigYaml, UnknownPresetListsTheValidOnes) {
  const std::string e = errorOf("localizer: {preset: magic}");
  EXPECT_NE(e.find("localizer.preset"), std::string::npos) << e;
  EXPECT_NE(e.find("self_tuning_cov"), std::string::npos) << e;
}

TEST(LocalizerConfigYaml, MissingFileIsAClearError) {
  try {
    lanegeo::io::loadLocalizerConfig("/nonexistent/lanegeo.yaml");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/lanegeo.yaml"), std::string::npos);
  }
}

/// Every leaf key of a YAML map, dotted.
void leaves(const YAML::Node& n, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& kv : n) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (kv.second.IsMap()) leaves(kv.second, key, out); else out.insert(key);
  }
}

TEST(LocalizerConfigYaml, ShippedConfigDocumentsEveryParameterAndLoads) {
  const char* src = std::getenv("LANEGEO_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  const std::string path = std::string(src) + "/config/lanegeo.yaml";
  const auto c = lanegeo::io::loadLocalizerConfig(path);  // throws on any unknown key
  EXPECT_EQ(c.preset, "self_tuning_cov");
  std::set<std::string> documented;
  leaves(YAML::LoadFile(path)["localizer"], "", documented);
  documented.erase("preset");
  const auto keys = lanegeo::io::localizerConfigKeys();
  EXPECT_EQ(documented, std::set<std::string>(keys.begin(), keys.end()));
}

}  // namespace
