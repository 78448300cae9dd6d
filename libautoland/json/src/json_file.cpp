#include <autoland/base/files.hpp>
#include <autoland/json/json_file.hpp>

#include <cmath>
#include <limits>

namespace autoland {

nlohmann::json parseJson(const std::string& text, const std::string& where) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond double's range (1e7588).
    throw IoError(where + ": not valid JSON (" + std::string(e.what()) + ")");
  }
}

nlohmann::json readJsonFile(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw IoError(path.string() + ": no such file");
  return parseJson(readTextFile(path), path.string());
}

int checkFormat(const nlohmann::json& j, const std::string& where, const std::string& format, int max_version,
                bool allow_missing_format) {
  if (!j.is_object()) throw IoError(where + ": must hold a JSON object (an " + format + " file)");
  if (!j.contains("format")) {
    if (!allow_missing_format) throw IoError(where + ": no \"format\" key (not an " + format + " file)");
  } else if (!j.at("format").is_string() || j.at("format").get<std::string>() != format) {
    throw IoError(where + ": format is " + j.at("format").dump() + ", expected \"" + format + "\"");
  }
  if (!j.contains("version")) {
    if (allow_missing_format && !j.contains("format")) return 1;
    throw IoError(where + ": no \"version\" key");
  }
  const nlohmann::json& v = j.at("version");
  if (!v.is_number_integer() || v.get<long long>() < 1) throw IoError(where + ": version " + v.dump() + " is not a version number");
  if (v.get<long long>() > max_version) {
    throw IoError(where + ": " + format + " version " + v.dump() + " is newer than this build reads (up to " +
                  std::to_string(max_version) + ")");
  }
  return static_cast<int>(v.get<long long>());
}

const nlohmann::json& jsonKey(const nlohmann::json& obj, const char* key, const std::string& where) {
  if (!obj.is_object() || !obj.contains(key)) throw IoError(where + ": missing key '" + key + "'");
  return obj.at(key);
}

double jsonNumber(const nlohmann::json& obj, const char* key, const std::string& where) {
  const nlohmann::json& v = jsonKey(obj, key, where);
  if (!v.is_number()) throw IoError(where + ": key '" + key + "' must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw IoError(where + ": key '" + key + "' is not finite");
  return d;
}

int jsonInt(const nlohmann::json& obj, const char* key, const std::string& where) {
  const double d = jsonNumber(obj, key, where);
  if (!(d >= static_cast<double>(std::numeric_limits<int>::min()) && d <= static_cast<double>(std::numeric_limits<int>::max())) ||
      d != std::floor(d)) {
    throw IoError(where + ": key '" + key + "' must be a whole number from " + std::to_string(std::numeric_limits<int>::min()) +
                  " to " + std::to_string(std::numeric_limits<int>::max()));
  }
  return static_cast<int>(d);
}

std::string jsonString(const nlohmann::json& obj, const char* key, const std::string& where) {
  const nlohmann::json& v = jsonKey(obj, key, where);
  if (!v.is_string()) throw IoError(where + ": key '" + key + "' must be a string");
  return v.get<std::string>();
}

}  // namespace autoland
