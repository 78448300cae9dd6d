#include <autoland/core/selection.hpp>
#include <autoland/io/sites_json.hpp>

#include <nlohmann/json.hpp>

namespace autoland::io {

using ojson = nlohmann::ordered_json;

namespace {

ojson point(const Eigen::Vector3d& p) { return ojson::array({p.x(), p.y(), p.z()}); }

ojson clusterJson(const Cluster& c) {
  return {{"p_W", point(c.p_W)}, {"score", c.score}, {"members", c.members}};
}

}  // namespace

std::string sitesToJson(const SitesDocument& doc) {
  ojson j;
  j["format"] = "autoland-sites";
  j["version"] = kSitesFormatVersion;
  j["method"] = doc.method;
  j["preset"] = doc.preset;
  j["scene"] = doc.scene_id;
  ojson params = ojson::object();
  for (const auto& [name, value] : doc.params) params[name] = value;
  j["params"] = params;
  ojson frames = ojson::array();
  for (const FrameCandidates& f : doc.frames) {
    ojson cands = ojson::array();
    for (const Candidate& c : f.candidates) {
      cands.push_back({{"u", c.u}, {"v", c.v}, {"p_W", point(c.p_W)}, {"score", c.score}});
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
      sites.push_back({{"frame_id", frame_id}, {"u", s.u}, {"v", s.v}, {"p_W", point(s.p_W)}, {"score", s.score}});
    }
  }
  j["sites"] = sites;
  ojson clusters = ojson::array();
  for (const Cluster& c : doc.clusters) clusters.push_back(clusterJson(c));
  j["clusters"] = clusters;
  j["dropped_candidates"] = doc.dropped_candidates;
  ojson sel;
  sel["planned"] = "clusters, best first";
  sel["low_battery"] = doc.low_battery ? clusterJson(*doc.low_battery) : ojson(nullptr);
  if (doc.remote_station_W) {
    sel["lost_link"] = {{"remote_station_W", point(*doc.remote_station_W)},
                        {"min_score", doc.lost_link_min_score},
                        {"site", doc.lost_link ? clusterJson(*doc.lost_link) : ojson(nullptr)}};
  } else {
    sel["lost_link"] = nullptr;
  }
  j["selection"] = sel;
  return j.dump(1) + "\n";
}

SequenceSites::SequenceSites(const Detector& detector, const std::string& preset, const std::string& scene_id)
    : detector_(&detector), sites_(detector.siteListParams()) {
  doc_.method = detector.name();
  doc_.preset = preset;
  doc_.scene_id = scene_id;
}

void SequenceSites::add(const std::string& frame_id, std::vector<Candidate> candidates) {
  sites_.add(candidates, static_cast<int>(doc_.frames.size()));
  doc_.site_frame_ids.push_back(frame_id);
  doc_.frames.push_back({frame_id, std::move(candidates)});
}

const SitesDocument& SequenceSites::finish(const std::optional<Eigen::Vector3d>& remote_station_W, double min_safe) {
  doc_.params = detector_->params();
  doc_.sites = &sites_;
  doc_.clusters = sites_.clusters();
  doc_.dropped_candidates = sites_.droppedCount();
  doc_.low_battery = chooseLowBattery(doc_.clusters);
  if (remote_station_W) {
    doc_.remote_station_W = remote_station_W;
    doc_.lost_link_min_score = min_safe;
    doc_.lost_link = chooseLostLink(doc_.clusters, *remote_station_W, min_safe);
  }
  return doc_;
}

}  // namespace autoland::io
