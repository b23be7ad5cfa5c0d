#include "lanegeo/io/localizer_config_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <type_traits>

#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/yaml_file.hpp"
#include "localizer_config_fields.hpp"

namespace lanegeo::io {

namespace {

using Setter = std::function<void(const YAML::Node&, const std::string& key)>;

std::string expected(const char* what) { return std::string("expected ") + what; }

double parseDouble(const YAML::Node& n) {
  const double v = n.as<double>();
  if (!std::isfinite(v)) throw std::invalid_argument(expected("a finite number"));
  return v;
}

template <class T>
T parseValue(const YAML::Node& n) {
  if (!n.IsScalar()) throw std::invalid_argument(expected("a scalar value"));
  try {
    if constexpr (std::is_same_v<T, bool>) {
      return n.as<bool>();
    } else if constexpr (std::is_same_v<T, double>) {
      return parseDouble(n);
    } else if constexpr (std::is_same_v<T, core::RobustLoss>) {
      static const std::map<std::string, core::RobustLoss> names = {
          {"none", core::RobustLoss::None}, {"huber", core::RobustLoss::Huber},
          {"dcs", core::RobustLoss::Dcs}, {"gnc_tls", core::RobustLoss::GncTls},
          {"convex_relaxation", core::RobustLoss::ConvexRelaxation}};
      const auto it = names.find(n.Scalar());
      if (it == names.end())
        throw std::invalid_argument(expected("none, huber, dcs, gnc_tls or convex_relaxation"));
      return it->second;
    } else if constexpr (std::is_same_v<T, core::WindowSolver>) {
      static const std::map<std::string, core::WindowSolver> names = {
          {"dense_lm", core::WindowSolver::DenseLm}, {"ceres", core::WindowSolver::Ceres}};
      const auto it = names.find(n.Scalar());
      if (it == names.end()) throw std::invalid_argument(expected("dense_lm or ceres"));
      return it->second;
    } else {
      static_assert(std::is_integral_v<T>);
      const std::string& s = n.Scalar();
      if (std::is_unsigned_v<T> && !s.empty() && s[0] == '-') {
        throw std::invalid_argument(expected("a non-negative integer"));
      }
      return n.as<T>();
    }
  } catch (const YAML::BadConversion&) {
    if constexpr (std::is_same_v<T, bool>) throw std::invalid_argument(expected("true or false"));
    if constexpr (std::is_integral_v<T>) throw std::invalid_argument(expected("an integer"));
    throw std::invalid_argument(expected("a number"));
  }
}

std::map<std::string, Setter> settersFor(core::LocalizerConfig& config) {
  std::map<std::string, Setter> setters;
  detail::visitLocalizerFields(config, [&](const char* key, auto& field) {
    using T = std::decay_t<decltype(field)>;
    setters.emplace(key, [&field](const YAML::Node& n, const std::string&) {
      field = parseValue<T>(n);
    });
  });
  return setters;
}

std::size_t lineOf(const YAML::Node& n) { return static_cast<std::size_t>(n.Mark().line) + 1; }

/// Applies every leaf of `node` (a map) below `prefix`.
void applyMap(const YAML::Node& node, const std::string& prefix,
              const std::map<std::string, Setter>& setters, const std::string& source,
              int depth) {
  if (depth > 8) throw IoError(source, lineOf(node), prefix, "nesting too deep");
  for (const auto& kv : node) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (key == "preset") continue;
    const auto it = setters.find(key);
    if (it == setters.end()) {
      if (kv.second.IsMap()) {
        applyMap(kv.second, key, setters, source, depth + 1);
        continue;
      }
      throw IoError(source, lineOf(kv.first), "localizer." + key, "unknown parameter");
    }
    try {
      it->second(kv.second, key);
    } catch (const std::invalid_argument& e) {
      throw IoError(source, lineOf(kv.second), "localizer." + key, e.what());
    }
  }
}

}  // namespace

core::LocalizerConfig localizerConfigFromYaml(const YAML::Node& localizer,
                                              const std::string& source,
                                              const std::string& preset_override) {
  if (localizer && !localizer.IsNull() && !localizer.IsMap()) {
    throw IoError(source, lineOf(localizer), "localizer", "expected a map of parameters");
  }
  std::string preset = "self_tuning_cov";
  if (localizer && localizer["preset"]) preset = localizer["preset"].as<std::string>();
  if (!preset_override.empty()) preset = preset_override;
  core::LocalizerConfig config;
  try {
    config = core::presetConfig(preset);
  } catch (const std::invalid_argument& e) {
    throw IoError(source, "localizer.preset", e.what());
  }
  if (localizer && localizer.IsMap()) {
    applyMap(localizer, "", settersFor(config), source, 0);
  }
  try {
    core::validateConfig(config);
  } catch (const std::invalid_argument& e) {
    throw IoError(source, "localizer", e.what());
  }
  return config;
}

core::LocalizerConfig loadLocalizerConfig(const std::string& path,
                                          const std::string& preset_override) {
  const YAML::Node root = loadYamlMapFile(path);
  return localizerConfigFromYaml(root["localizer"], path, preset_override);
}

YAML::Node loadYamlMapFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw IoError(path, "", "cannot read the file");
  } catch (const YAML::ParserException& e) {
    throw IoError(path, static_cast<std::size_t>(e.mark.line) + 1, "", e.msg);
  }
  if (!root.IsMap()) throw IoError(path, "", "expected a YAML map at the top level");
  return root;
}

std::vector<std::string> localizerConfigKeys() {
  core::LocalizerConfig config;
  std::vector<std::string> keys;
  detail::visitLocalizerFields(config, [&](const char* key, auto&) { keys.emplace_back(key); });
  return keys;
}

}  // namespace lanegeo::io
