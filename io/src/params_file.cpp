#include <autoland/base/files.hpp>
#include <autoland/json/json_file.hpp>
#include <autoland/io/params_file.hpp>

namespace autoland::io {

void writeParamsFile(const std::filesystem::path& path, const std::string& method, const std::map<std::string, double>& params,
                     const std::string& extra_json) {
  nlohmann::ordered_json j;
  j["format"] = "autoland-params";
  j["version"] = kParamsFormatVersion;
  j["method"] = method;
  j["params"] = params;
  if (!extra_json.empty()) {
    const nlohmann::json extra = parseJson(extra_json, "writeParamsFile extra");
    for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  }
  writeFileAtomic(path, j.dump(2) + "\n");
}

std::map<std::string, double> readParamsFile(const std::filesystem::path& path) {
  const std::string where = path.string();
  const nlohmann::json j = readJsonFile(path);
  checkFormat(j, where, "autoland-params", kParamsFormatVersion, true);
  const nlohmann::json& params = jsonKey(j, "params", where);
  if (!params.is_object()) throw IoError(where + ": expected an object with a \"params\" object");
  std::map<std::string, double> out;
  for (auto it = params.begin(); it != params.end(); ++it) {
    if (it.value().is_boolean()) {
      out[it.key()] = it.value().get<bool>() ? 1.0 : 0.0;
    } else if (it.value().is_number()) {
      out[it.key()] = it.value().get<double>();
    } else {
      throw IoError(where + ": params." + it.key() + " must be a number");
    }
  }
  return out;
}

}  // namespace autoland::io
