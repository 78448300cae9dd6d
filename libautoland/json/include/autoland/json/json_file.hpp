// Reading JSON files the one way every reader of autoland does: parse errors, a foreign format and a
// newer version each become one IoError line that names the file. Include only where JSON is parsed.
#pragma once

#include <autoland/base/errors.hpp>
#include <autoland/base/params.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

namespace autoland {

// Parses text; IoError "<where>: not valid JSON (...)".
nlohmann::json parseJson(const std::string& text, const std::string& where);
// Reads and parses a file; IoError naming the file when it is missing, unreadable or not JSON.
nlohmann::json readJsonFile(const std::filesystem::path& path);

// Checks j["format"] == format and 1 <= j["version"] <= max_version; returns the version. A file without
// "format" is refused as foreign unless allow_missing_format, when its version counts as 1.
int checkFormat(const nlohmann::json& j, const std::string& where, const std::string& format, int max_version,
                bool allow_missing_format = false);

// Members of an object with one message shape: "<where>: missing key 'k'", "... must be a number".
const nlohmann::json& jsonKey(const nlohmann::json& obj, const char* key, const std::string& where);
double jsonNumber(const nlohmann::json& obj, const char* key, const std::string& where);
// A whole number that an int holds ("... must be a whole number from -2147483648 to 2147483647"): a cast of a
// larger double to int is undefined (found by fuzz_dataset_manifest: a width of 6.6e107).
int jsonInt(const nlohmann::json& obj, const char* key, const std::string& where);
std::string jsonString(const nlohmann::json& obj, const char* key, const std::string& where);

// A number, or null where it is not finite (JSON has no NaN or infinity): what every writer of metrics puts for
// "no value".
inline nlohmann::ordered_json numberOrNull(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); }

// A params struct as a JSON object in table order (integers as integers, booleans as booleans, lists
// as arrays), and the members of such an object set by name (unknown names refused).
template <class P>
nlohmann::ordered_json paramsToJson(const P& params, const ParamTable<P>& table) {
  P copy = params;
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const ParamField<P>& f : table) {
    const ParamRef r = f.ref(copy);
    if (const auto* l = std::get_if<std::vector<double>*>(&r)) out[f.name] = **l;
    else if (const auto* b = std::get_if<bool*>(&r)) out[f.name] = **b;
    else if (const auto* i = std::get_if<int*>(&r)) out[f.name] = **i;
    else if (const auto* n = std::get_if<std::size_t*>(&r)) out[f.name] = **n;
    else out[f.name] = paramNumber(r);
  }
  return out;
}

template <class P>
void paramsFromJson(P& params, const ParamTable<P>& table, const nlohmann::json& obj, const std::string& where) {
  if (!obj.is_object()) throw IoError(where + ": parameters must be a JSON object");
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    try {
      if (it.value().is_array()) {
        std::vector<double> values;
        for (const auto& v : it.value()) {
          if (!v.is_number()) throw std::invalid_argument(it.key() + " must hold numbers");
          values.push_back(v.get<double>());
        }
        setParamList(params, table, it.key(), values, where);
      } else if (it.value().is_boolean()) {
        setParam(params, table, it.key(), it.value().get<bool>() ? 1.0 : 0.0, where);
      } else if (it.value().is_number()) {
        setParam(params, table, it.key(), it.value().get<double>(), where);
      } else {
        throw std::invalid_argument(where + ": " + it.key() + " must be a number");
      }
    } catch (const std::invalid_argument& e) {
      throw IoError(e.what());
    }
  }
}

}  // namespace autoland
