// The Localizer's parameters from YAML (config/lanegeo.yaml documents every key).
//
// Layout: a `localizer:` section; inside it `preset` (default self_tuning_cov) picks the
// starting values, then every other key overrides one field, with the section = the
// member name of core::LocalizerConfig, e.g.
//   localizer:
//     preset: self_tuning_cov
//     dcsac: {search_x_m: 5.0, inlier_threshold_m: 0.3}
// Unknown keys, values of the wrong type and values out of range are errors naming the
// file, the dotted key and the line.
#pragma once

#include <string>
#include <vector>

#include "lanegeo/core/localizer_config.hpp"

namespace YAML {
class Node;
}

namespace lanegeo::io {

/// Reads the `localizer:` section of a YAML file. `preset_override`, when not empty,
/// replaces the file's `preset` (e.g. `lanegeo run --method`). Throws IoError.
core::LocalizerConfig loadLocalizerConfig(const std::string& path,
                                          const std::string& preset_override = "");

/// The same from an already parsed `localizer:` node; `source` names it in errors.
core::LocalizerConfig localizerConfigFromYaml(const YAML::Node& localizer,
                                              const std::string& source,
                                              const std::string& preset_override = "");

/// Every key the loader accepts, dotted ("dcsac.search_x_m"), in declaration order.
std::vector<std::string> localizerConfigKeys();

}  // namespace lanegeo::io
