#include <autoland/base/files.hpp>
#include <autoland/detectors/all.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/pictures.hpp>
#include <autoland/io/sites_json.hpp>
#include <autoland/jobs/detect.hpp>

#include <algorithm>

namespace autoland::jobs {

namespace fs = std::filesystem;

std::string presetForSituation(const std::string& method, const std::string& preset, const std::string& situation) {
  if (situation != "planned" && situation != "low-battery" && situation != "lost-link") {
    throw std::invalid_argument("unknown situation '" + situation + "' (planned, low-battery or lost-link)");
  }
  if (situation == "low-battery" && preset.empty()) return detectors::registry().info(method).emergency_preset;
  return preset;
}

std::vector<DetectSummary> runDetectJob(const DetectJob& job, const DetectProgress& progress) {
  const io::DatasetReader reader(job.dataset);
  std::vector<std::string> scenes = job.scenes.empty() ? reader.info().scenes : job.scenes;
  for (const std::string& s : scenes) {
    const auto& known = reader.info().scenes;
    if (std::find(known.begin(), known.end(), s) == known.end()) {
      throw IoError("scene '" + s + "' is not in " + (job.dataset / "dataset.json").string());
    }
  }
  if (job.max_frames < 0) throw std::invalid_argument("max_frames must be >= 0");
  reader.checkSource(job.source);
  if (job.situation == "lost-link" && !job.remote_station_W) {
    throw std::invalid_argument("the lost-link situation needs the remote station's position");
  }
  DetectorConfig config = job.config;
  config.preset = presetForSituation(job.method, config.preset, job.situation);
  // Built before any output is written, so that a bad method or parameter leaves nothing behind.
  std::unique_ptr<Detector> detector = detectors::registry().create(job.method, config);
  ensureWritableDirectory(job.out);

  std::vector<DetectSummary> summaries;
  for (const std::string& scene : scenes) {
    std::vector<io::FrameRecord> frames = reader.frames(scene);
    if (job.max_frames > 0 && static_cast<int>(frames.size()) > job.max_frames) frames.resize(job.max_frames);
    const fs::path scene_out = job.out / scene;
    ensureWritableDirectory(scene_out);
    const fs::path pictures = scene_out / "pictures";
    if (job.save_costmaps) ensureWritableDirectory(pictures);

    detector->reset();
    io::SequenceSites sequence(*detector, config.preset, scene, job.source.depthName(), job.source.poseName());
    DetectSummary summary;
    summary.scene_id = scene;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (progress) progress(scene, static_cast<int>(i), static_cast<int>(frames.size()));
      const io::FrameRecord& rec = frames[i];
      const DetectorFrame frame = reader.loadFrame(scene, rec, job.source);
      DetectorOutput out = detector->process(frame);
      summary.candidates += out.candidates.size();
      if (job.save_costmaps) {
        for (const NamedMap& m : out.maps) {
          io::writePng(pictures / (rec.frame_id + "_" + m.name + ".png"), io::colourizeMap(m.map, out.valid));
        }
        io::writePng(pictures / (rec.frame_id + "_candidates.png"),
                     io::drawCandidates(frame.rgb, frame.depth_m, frame.camera, out.candidates, detector->uavRadius()));
      }
      sequence.add(rec.frame_id, std::move(out.candidates), out.refused);
    }
    const io::SitesDocument& doc = sequence.finish(job.remote_station_W);
    summary.sites_json = scene_out / "sites.json";
    writeFileAtomic(summary.sites_json, io::sitesToJson(doc));
    summary.frames = static_cast<int>(frames.size());
    summary.sites = sequence.sites().size();
    summary.clusters = doc.clusters.size();
    if (job.save_costmaps) summary.pictures_dir = pictures;
    summaries.push_back(summary);
  }
  return summaries;
}

}  // namespace autoland::jobs
