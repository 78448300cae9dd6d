#include <autoland/io/sensor_json.hpp>
#include <autoland/json/json_file.hpp>

#include <cmath>

namespace autoland::io {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

// A parameter that may be absent (earlier and hand-written datasets) but has its type where it is there.
void optionalNumber(const json& obj, const char* key, const std::string& where, double& out) {
  if (obj.contains(key)) out = jsonNumber(obj, key, where);
}
void optionalInt(const json& obj, const char* key, const std::string& where, int& out) {
  if (obj.contains(key)) out = jsonInt(obj, key, where);
}
void optionalBool(const json& obj, const char* key, const std::string& where, bool& out) {
  if (!obj.contains(key)) return;
  if (!obj.at(key).is_boolean()) throw IoError(where + ": key '" + key + "' must be true or false");
  out = obj.at(key).get<bool>();
}
void optionalList(const json& obj, const char* key, const std::string& where, std::vector<double>& out) {
  if (!obj.contains(key)) return;
  const json& a = obj.at(key);
  if (!a.is_array()) throw IoError(where + ": key '" + key + "' must be a list of numbers");
  out.clear();
  for (const json& v : a) {
    if (!v.is_number()) throw IoError(where + ": key '" + key + "' must be a list of numbers");
    out.push_back(v.get<double>());
  }
}

ojson sgbmToJson(const SgbmDescription& s) {
  return {{"mode", "SGBM (5 paths)"}, {"num_disparities", s.num_disparities}, {"block_size", s.block_size},
          {"P1", s.p1}, {"P2", s.p2}, {"uniqueness_ratio", s.uniqueness_ratio}, {"speckle_window_px", s.speckle_window_px},
          {"speckle_range_px", s.speckle_range_px}, {"disp12_max_diff_px", s.disp12_max_diff_px},
          {"image_noise_dn", s.image_noise_dn}, {"wls", s.wls}, {"wls_min_confidence", s.wls_min_confidence}};
}

SgbmDescription sgbmFromJson(const json& j, const std::string& where) {
  SgbmDescription s;
  optionalInt(j, "num_disparities", where, s.num_disparities);
  optionalInt(j, "block_size", where, s.block_size);
  optionalInt(j, "P1", where, s.p1);
  optionalInt(j, "P2", where, s.p2);
  optionalInt(j, "uniqueness_ratio", where, s.uniqueness_ratio);
  optionalInt(j, "speckle_window_px", where, s.speckle_window_px);
  optionalInt(j, "speckle_range_px", where, s.speckle_range_px);
  optionalInt(j, "disp12_max_diff_px", where, s.disp12_max_diff_px);
  optionalNumber(j, "image_noise_dn", where, s.image_noise_dn);
  optionalBool(j, "wls", where, s.wls);
  optionalNumber(j, "wls_min_confidence", where, s.wls_min_confidence);
  return s;
}

ojson modelToJson(const StereoModelDescription& m) {
  return {{"sigma_d_px", m.sigma_d_px}, {"quantum_px", m.quantum_px}, {"texture_dn", m.texture_dn},
          {"measured_share", m.measured_share}, {"wrong_share", m.wrong_share}, {"sigma_d_by_texture", m.sigma_d_by_texture},
          {"pixel_locking", m.pixel_locking}, {"sigma_wrong_px", m.sigma_wrong_px}, {"blob_px", m.blob_px},
          {"block_size", m.block_size}, {"edge_px", m.edge_px}, {"edge_step_px", m.edge_step_px}};
}

StereoModelDescription modelFromJson(const json& j, const std::string& where) {
  StereoModelDescription m;
  optionalNumber(j, "sigma_d_px", where, m.sigma_d_px);
  optionalNumber(j, "quantum_px", where, m.quantum_px);
  optionalList(j, "texture_dn", where, m.texture_dn);
  optionalList(j, "measured_share", where, m.measured_share);
  optionalList(j, "wrong_share", where, m.wrong_share);
  optionalList(j, "sigma_d_by_texture", where, m.sigma_d_by_texture);
  optionalNumber(j, "pixel_locking", where, m.pixel_locking);
  optionalNumber(j, "sigma_wrong_px", where, m.sigma_wrong_px);
  optionalInt(j, "blob_px", where, m.blob_px);
  optionalInt(j, "block_size", where, m.block_size);
  optionalInt(j, "edge_px", where, m.edge_px);
  optionalNumber(j, "edge_step_px", where, m.edge_step_px);
  return m;
}

const json& objectAt(const json& j, const char* key, const std::string& where) {
  const json& o = j.at(key);
  if (!o.is_object()) throw IoError(where + ": key '" + key + "' must be an object");
  return o;
}

}  // namespace

ojson sensorToJson(const SensorDescription& s) {
  ojson j = ojson::object();
  if (s.rig) {
    j["rig"] = {{"type", "rectified stereo"}, {"baseline_m", s.rig->baseline_m},
                {"right_camera", "T_W_R = T_W_C * translation(baseline_m, 0, 0), the same intrinsics"},
                {"fb_px_m", s.rig->fb_px_m}};
  }
  ojson st = {{"method", s.stereo}};
  if (s.hasStereo()) {
    st["nearest_m"] = s.nearest_m;
    st["sgbm"] = sgbmToJson(s.sgbm);
    st["model"] = modelToJson(s.model);
    if (s.disparity_at_max_height_px) st["disparity_at_max_height_px"] = *s.disparity_at_max_height_px;
  }
  j["stereo"] = st;
  if (s.depth_noise_k_per_m) {
    j["depth_noise"] = {{"model", "gaussian, sigma_z = k z^2, independent per pixel"}, {"k_per_m", *s.depth_noise_k_per_m}};
  }
  return j;
}

SensorDescription sensorFromJson(const json& j, const std::string& where) {
  SensorDescription s;
  if (j.contains("rig") && j.at("rig").is_object()) {
    const json& r = j.at("rig");
    RigDescription rig;
    rig.baseline_m = jsonNumber(r, "baseline_m", where + " rig");
    if (!std::isfinite(rig.baseline_m) || rig.baseline_m <= 0.0) throw IoError(where + ": rig baseline_m must be positive");
    optionalNumber(r, "fb_px_m", where + " rig", rig.fb_px_m);
    s.rig = rig;
  }
  if (j.contains("stereo") && j.at("stereo").is_object()) {
    const json& st = j.at("stereo");
    if (st.contains("method") && st.at("method").is_string()) s.stereo = st.at("method").get<std::string>();
    if (s.stereo.empty()) s.stereo = "none";
    optionalNumber(st, "nearest_m", where + " stereo", s.nearest_m);
    if (st.contains("sgbm")) s.sgbm = sgbmFromJson(objectAt(st, "sgbm", where + " stereo"), where + " stereo sgbm");
    if (st.contains("model")) s.model = modelFromJson(objectAt(st, "model", where + " stereo"), where + " stereo model");
    if (st.contains("disparity_at_max_height_px")) {
      s.disparity_at_max_height_px = jsonNumber(st, "disparity_at_max_height_px", where + " stereo");
    }
  }
  if (j.contains("depth_noise")) {
    const double k = jsonNumber(jsonKey(j, "depth_noise", where), "k_per_m", where + " depth_noise");
    if (!(k >= 0.0) || !std::isfinite(k)) throw IoError(where + ": depth_noise k_per_m must be finite and not negative");
    s.depth_noise_k_per_m = k;
  }
  return s;
}

}  // namespace autoland::io
