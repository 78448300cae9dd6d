// The registry factory of a baseline: its defaults (or a preset's), the config's overrides by the params
// table, validated.
#pragma once

#include <autoland/baselines/baselines.hpp>

namespace autoland::baselines {

template <class Params>
Params paramsFromConfig(const DetectorConfig& config, const std::string& who, Params params = Params()) {
  for (const auto& [k, v] : config.overrides) setParam(params, Params::table(), k, v, who);
  params.validate();
  return params;
}

// Every baseline has only its defaults, under the preset name "default".
inline std::vector<std::string> defaultPresetOnly() { return {"default"}; }

}  // namespace autoland::baselines
