// dataset.json's keys for the sensor (io/sensor_description.hpp): "rig", "stereo" and "depth_noise". Include only
// where JSON is written or parsed; link autoland::json as well.
#pragma once

#include <autoland/io/sensor_description.hpp>

#include <nlohmann/json.hpp>

#include <string>

namespace autoland::io {

// An object with the keys "rig" (when there is one), "stereo" (always: {"method": "none"} without stereo) and
// "depth_noise" (when there is added noise), each a part of dataset.json.
nlohmann::ordered_json sensorToJson(const SensorDescription& sensor);

// The same keys read from dataset.json (`manifest`, named `where` in errors). Each key and each parameter is
// optional, as datasets of earlier versions and hand-written ones have them; a parameter that is there must have its
// type (IoError "<where> stereo sgbm: key 'block_size' must be a number"); a rig's baseline must be positive and
// depth_noise's k_per_m finite and not negative.
SensorDescription sensorFromJson(const nlohmann::json& manifest, const std::string& where);

}  // namespace autoland::io
