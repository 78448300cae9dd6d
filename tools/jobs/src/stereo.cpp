#include <autoland/json/json_file.hpp>
#include <autoland/core/classes.hpp>
#include <autoland/core/depth.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/jobs/stereo.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <tuple>

namespace autoland::jobs {

StereoErrorResult measureStereoError(const StereoErrorJob& job, const std::function<void(int, int)>& progress) {
  const io::DatasetReader reader(job.dataset);
  io::FrameSource source;
  source.depth = io::FrameSource::Depth::kStereo;
  reader.checkSource(source);
  StereoErrorResult r;
  r.rig.baseline_m = reader.info().sensor.baseline_m();
  r.camera = reader.info().camera;
  r.method = reader.info().sensor.hasStereo() ? reader.info().sensor.stereo : std::string();
  r.model_sigma_d_px = reader.info().sensor.model.sigma_d_px;
  r.prefilter = job.prefilter;
  const DepthNoise noise = reader.depthNoise(source);
  r.sigma_d_px = noise.k_per_m * r.rig.fb(r.camera);
  std::vector<std::pair<std::string, io::FrameRecord>> todo;
  for (const std::string& scene : reader.info().scenes) {
    std::vector<io::FrameRecord> frames = reader.frames(scene);
    if (job.max_frames > 0 && static_cast<int>(frames.size()) > job.max_frames) frames.resize(job.max_frames);
    for (auto& f : frames) todo.emplace_back(scene, std::move(f));
  }
  for (std::size_t i = 0; i < todo.size(); ++i) {
    if (progress) progress(static_cast<int>(i), static_cast<int>(todo.size()));
    const auto& [scene, rec] = todo[i];
    const cv::Mat truth = reader.loadDepth(scene, rec), rgb = reader.loadRgb(scene, rec);
    cv::Mat stereo = reader.loadStereoDepth(scene, rec);
    if (job.prefilter != DepthPrefilter::kNone) {
      cv::Mat clean, valid, scratch;
      sanitizeDepth(stereo, DepthRange{}, clean, valid);
      prefilterDepth(clean, valid, DepthRange{}, job.prefilter, noise, scratch);
      stereo = clean;
    }
    r.stats.add(truth, stereo, reader.loadSemantic(scene, rec), rgb, r.rig, r.camera);
    r.calibration.add(truth, stereo, rgb, r.rig, r.camera, r.sigma_d_px);
  }
  return r;
}

std::string stereoErrorToJson(const StereoErrorResult& r) {
  using ojson = nlohmann::ordered_json;
  auto num = [](double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); };
  ojson j;
  j["format"] = "autoland-stereo-error";
  j["version"] = 1;
  j["method"] = r.method;
  j["baseline_m"] = r.rig.baseline_m;
  j["fb_px_m"] = r.rig.fb(r.camera);
  j["frames"] = r.stats.frames;
  j["sigma_d_px"] = num(r.stats.dd_all.robustSigma());
  j["model_sigma_d_px"] = r.model_sigma_d_px;
  j["prefilter"] = depthPrefilterName(r.prefilter);
  ojson cal;
  for (const auto& [name, score, sd] : {std::tuple{"rig", &r.calibration.rig, r.sigma_d_px},
                                        std::tuple{"texture", &r.calibration.texture, -1.0}}) {
    if (score->judged == 0) continue;
    cal[name] = {{"judged_px", score->judged}, {"within_1_sigma", score->share(1)}, {"within_2_sigma", score->share(2)},
                 {"within_3_sigma", score->share(3)}, {"median_abs_dz_over_sigma", num(score->ratio.quantile(0.5))}};
    if (sd >= 0) cal[name]["sigma_d_px"] = sd;
  }
  j["sigma_calibration"] = cal;
  ojson bins = ojson::array();
  for (const sensor::RangeBin& b : r.stats.bins) {
    if (b.truth == 0) continue;
    ojson hist = ojson::array();
    for (auto c : b.dd.bins()) hist.push_back(c);
    const double mid = std::isfinite(b.hi_m) ? 0.5 * (b.lo_m + b.hi_m) : b.lo_m;
    bins.push_back({{"lo_m", b.lo_m}, {"hi_m", num(b.hi_m)}, {"truth_px", b.truth}, {"measured_px", b.measured},
                    {"measured_share", static_cast<double>(b.measured) / static_cast<double>(b.truth)},
                    {"median_abs_dz_m", num(b.abs_dz.quantile(0.5))}, {"p90_abs_dz_m", num(b.abs_dz.quantile(0.9))},
                    {"sigma_d_px", num(b.dd.robustSigma())},
                    {"theory_sigma_z_m_at_mid", num(r.rig.depthSigmaM(mid, r.stats.dd_all.robustSigma(), r.camera))},
                    {"dd_histogram", {{"lo_px", -sensor::ErrorHistogram::kBins / 2 * sensor::ErrorHistogram::kStep},
                                      {"step_px", sensor::ErrorHistogram::kStep}, {"counts", hist}}}});
  }
  j["range_bins"] = bins;
  ojson classes = ojson::array();
  for (int c = 0; c < 16; ++c) {
    if (r.stats.class_truth[c] == 0) continue;
    classes.push_back({{"class", c < static_cast<int>(kClasses.size()) ? kClasses[c].name : "unknown"}, {"truth_px", r.stats.class_truth[c]},
                       {"measured_share", static_cast<double>(r.stats.class_measured[c]) / static_cast<double>(r.stats.class_truth[c])},
                       {"sigma_d_px", num(r.stats.class_dd[c].robustSigma())}});
  }
  j["classes"] = classes;
  ojson tex = ojson::array();
  for (int t = 0; t < 41; ++t) {
    if (r.stats.texture_truth[t] == 0) continue;
    tex.push_back({{"grey_sd_dn", t * 0.5 + 0.25}, {"truth_px", r.stats.texture_truth[t]},
                   {"measured_share", static_cast<double>(r.stats.texture_measured[t]) / static_cast<double>(r.stats.texture_truth[t])},
                   {"sigma_d_px", num(r.stats.texture_dd[t].robustSigma())},
                   {"off_share", r.stats.texture_judged[t] ? num(static_cast<double>(r.stats.texture_off[t]) / static_cast<double>(r.stats.texture_judged[t]))
                                                           : ojson(nullptr)}});
  }
  j["texture"] = tex;
  return j.dump(2) + "\n";
}

}  // namespace autoland::jobs
