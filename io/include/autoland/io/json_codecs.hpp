// The JSON of the small types that several files carry (the intrinsics in dataset.json and eval's shard.json, points
// in mission.json and plan.json), written and read here once. Codecs are named the project's one way: xToJson
// writes, xFromJson reads (IoError "<where>: ..." on a missing or mistyped member). Include only where JSON is
// written or parsed; link autoland::json as well.
#pragma once

#include <autoland/core/camera.hpp>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>

namespace autoland::io {

// {"width", "height", "fx", "fy", "cx", "cy"}, in that order.
nlohmann::ordered_json cameraToJson(const PinholeCamera& camera);
// The same object read back; IoError when a member is missing or not a number, or the camera is invalid.
PinholeCamera cameraFromJson(const nlohmann::json& j, const std::string& where);

// [x, y, z].
nlohmann::ordered_json vec3ToJson(const Eigen::Vector3d& v);

}  // namespace autoland::io
