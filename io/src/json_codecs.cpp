#include <autoland/io/json_codecs.hpp>
#include <autoland/json/json_file.hpp>

#include <stdexcept>

namespace autoland::io {

nlohmann::ordered_json cameraToJson(const PinholeCamera& c) {
  return {{"width", c.width}, {"height", c.height}, {"fx", c.fx}, {"fy", c.fy}, {"cx", c.cx}, {"cy", c.cy}};
}

PinholeCamera cameraFromJson(const nlohmann::json& j, const std::string& where) {
  PinholeCamera c;
  c.width = jsonInt(j, "width", where);
  c.height = jsonInt(j, "height", where);
  c.fx = jsonNumber(j, "fx", where);
  c.fy = jsonNumber(j, "fy", where);
  c.cx = jsonNumber(j, "cx", where);
  c.cy = jsonNumber(j, "cy", where);
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw IoError(where + ": " + e.what());
  }
  return c;
}

nlohmann::ordered_json vec3ToJson(const Eigen::Vector3d& v) { return nlohmann::ordered_json::array({v.x(), v.y(), v.z()}); }

}  // namespace autoland::io
