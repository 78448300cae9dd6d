#include <autoland/core/selection.hpp>
#include <autoland/io/sites_json.hpp>

#include <autoland/json/json_file.hpp>

#include <cmath>
#include <utility>

namespace autoland::io {

using ojson = nlohmann::ordered_json;

namespace {

ojson point(const Eigen::Vector3d& p) { return ojson::array({p.x(), p.y(), p.z()}); }

// The sigma fields, written only where the depth's noise was known (docs/conventions.md).
void addSigma(ojson& j, double sigma_height_m, double sigma_flatness_m, bool resolved) {
  if (!(sigma_height_m > 0.0) && !(sigma_flatness_m > 0.0)) return;
  j["sigma_height_m"] = sigma_height_m;
  j["sigma_flatness_m"] = sigma_flatness_m;
  j["resolved"] = resolved;
}

ojson clusterToJson(const Cluster& c) {
  ojson j = {{"p_W", point(c.p_W)}, {"score", c.score}, {"members", c.members}};
  addSigma(j, c.sigma_height_m, c.sigma_flatness_m, c.resolved);
  return j;
}

}  // namespace

std::string sitesToJson(const SitesDocument& doc) {
  ojson j;
  j["format"] = "autoland-sites";
  j["version"] = kSitesFormatVersion;
  j["method"] = doc.method;
  j["preset"] = doc.preset;
  j["source"] = {{"depth", doc.depth}, {"pose", doc.pose}};
  j["scene"] = doc.scene_id;
  ojson params = ojson::object();
  for (const auto& [name, value] : doc.params) params[name] = value;
  j["params"] = params;
  j["min_safe_score"] = doc.min_safe_score;
  ojson frames = ojson::array();
  for (const FrameCandidates& f : doc.frames) {
    ojson cands = ojson::array();
    for (const Candidate& c : f.candidates) {
      ojson cj = {{"u", c.u}, {"v", c.v}, {"p_W", point(c.p_W)}, {"score", c.score}};
      addSigma(cj, c.sigma_height_m, c.sigma_flatness_m, c.resolved);
      if (c.state != SiteState::kFrame) cj["state"] = siteStateName(c.state);
      cands.push_back(std::move(cj));
    }
    frames.push_back({{"frame_id", f.frame_id}, {"candidates", cands}});
  }
  j["frames"] = frames;
  ojson sites = ojson::array();
  if (doc.sites) {
    for (const Site& s : doc.sites->sites()) {
      const std::string frame_id =
          s.frame_index >= 0 && static_cast<std::size_t>(s.frame_index) < doc.site_frame_ids.size()
              ? doc.site_frame_ids[s.frame_index]
              : std::string();
      ojson sj = {{"frame_id", frame_id}, {"u", s.u}, {"v", s.v}, {"p_W", point(s.p_W)}, {"score", s.score}};
      addSigma(sj, s.sigma_height_m, s.sigma_flatness_m, s.resolved);
      if (sj.contains("resolved")) sj["observations"] = s.observations;
      if (s.state != SiteState::kFrame) sj["state"] = siteStateName(s.state);
      sites.push_back(std::move(sj));
    }
  }
  j["sites"] = sites;
  ojson clusters = ojson::array();
  for (const Cluster& c : doc.clusters) clusters.push_back(clusterToJson(c));
  j["clusters"] = clusters;
  j["dropped_candidates"] = doc.dropped_candidates;
  ojson sel;
  sel["planned"] = "clusters, best first";
  sel["low_battery"] = doc.low_battery ? clusterToJson(*doc.low_battery) : ojson(nullptr);
  if (doc.remote_station_W) {
    sel["lost_link"] = {{"remote_station_W", point(*doc.remote_station_W)},
                        {"min_score", doc.min_safe_score},
                        {"site", doc.lost_link ? clusterToJson(*doc.lost_link) : ojson(nullptr)}};
  } else {
    sel["lost_link"] = nullptr;
  }
  j["selection"] = sel;
  return j.dump(1) + "\n";
}

SequenceSites::SequenceSites(const Detector& detector, const std::string& preset, const std::string& scene_id,
                             const std::string& depth, const std::string& pose)
    : detector_(&detector), sites_(detector.siteListParams()) {
  doc_.method = detector.name();
  doc_.preset = preset;
  doc_.depth = depth;
  doc_.pose = pose;
  doc_.scene_id = scene_id;
}

void SequenceSites::add(const std::string& frame_id, std::vector<Candidate> candidates, const std::vector<Candidate>& refused) {
  sites_.add(candidates, static_cast<int>(doc_.frames.size()));
  sites_.refuse(refused);
  doc_.site_frame_ids.push_back(frame_id);
  doc_.frames.push_back({frame_id, std::move(candidates)});
}

const SitesDocument& SequenceSites::finish(const std::optional<Eigen::Vector3d>& remote_station_W) {
  doc_.params = reported_params_ ? *reported_params_ : detector_->params();
  doc_.min_safe_score = detector_->minSafeScore();
  doc_.sites = &sites_;
  doc_.clusters = sites_.clusters();
  doc_.dropped_candidates = sites_.droppedCount();
  doc_.low_battery = chooseLowBattery(doc_.clusters);
  if (remote_station_W) {
    doc_.remote_station_W = remote_station_W;
    doc_.lost_link = chooseLostLink(doc_.clusters, *remote_station_W, doc_.min_safe_score);
  }
  return doc_;
}

namespace {

SitesFile::Site siteFromJson(const nlohmann::json& c, const std::string& where) {
  SitesFile::Site s;
  const nlohmann::json& p = jsonKey(c, "p_W", where);
  if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number()) {
    throw IoError(where + ": p_W must be [x, y, z]");
  }
  s.p_W = Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  s.score = jsonNumber(c, "score", where);
  if (c.contains("members")) {
    const nlohmann::json& m = c.at("members");
    if (m.is_array()) s.members = static_cast<int>(m.size());
    else if (m.is_number_integer()) s.members = m.get<int>();
    else throw IoError(where + ": members must be a list or a count");
  }
  if (!s.p_W.allFinite()) throw IoError(where + ": p_W is not finite");
  for (const auto& [key, value] : {std::pair<const char*, double*>{"sigma_height_m", &s.sigma_height_m},
                                   std::pair<const char*, double*>{"sigma_flatness_m", &s.sigma_flatness_m}}) {
    if (!c.contains(key)) continue;
    *value = jsonNumber(c, key, where);
    if (!(*value >= 0.0) || !std::isfinite(*value)) throw IoError(where + ": " + key + " must be finite and not negative");
  }
  if (c.contains("resolved")) {
    if (!c.at("resolved").is_boolean()) throw IoError(where + ": resolved must be true or false");
    s.resolved = c.at("resolved").get<bool>();
  }
  return s;
}

}  // namespace

SitesFile readSitesFile(const std::filesystem::path& path) {
  const std::string where = path.string();
  const nlohmann::json j = readJsonFile(path);
  SitesFile f;
  f.version = checkFormat(j, where, "autoland-sites", kSitesFormatVersion);
  f.method = jsonString(j, "method", where);
  f.scene = jsonString(j, "scene", where);
  if (j.contains("preset") && j.at("preset").is_string()) f.preset = j.at("preset").get<std::string>();
  if (j.contains("source") && j.at("source").is_object()) {
    const auto& src = j.at("source");
    if (src.contains("depth") && src.at("depth").is_string()) f.depth = src.at("depth").get<std::string>();
    if (src.contains("pose") && src.at("pose").is_string()) f.pose = src.at("pose").get<std::string>();
  }
  if (j.contains("params")) {
    const nlohmann::json& params = j.at("params");
    if (!params.is_object()) throw IoError(where + ": params must be an object");
    for (auto it = params.begin(); it != params.end(); ++it) {
      if (!it.value().is_number()) throw IoError(where + ": params." + it.key() + " must be a number");
      f.params.emplace_back(it.key(), it.value().get<double>());
    }
  }
  if (j.contains("min_safe_score")) f.min_safe_score = jsonNumber(j, "min_safe_score", where);
  const nlohmann::json& clusters = jsonKey(j, "clusters", where);
  if (!clusters.is_array()) throw IoError(where + ": clusters must be a list");
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    f.clusters.push_back(siteFromJson(clusters[i], where + " clusters[" + std::to_string(i) + "]"));
  }
  if (j.contains("selection") && j.at("selection").is_object()) {
    const nlohmann::json& sel = j.at("selection");
    if (sel.contains("low_battery") && !sel.at("low_battery").is_null()) {
      f.low_battery = siteFromJson(sel.at("low_battery"), where + " selection.low_battery");
    }
    if (sel.contains("lost_link") && sel.at("lost_link").is_object() && sel.at("lost_link").contains("site") &&
        !sel.at("lost_link").at("site").is_null()) {
      f.lost_link = siteFromJson(sel.at("lost_link").at("site"), where + " selection.lost_link");
    }
  }
  return f;
}

}  // namespace autoland::io
