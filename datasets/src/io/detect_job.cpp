#include <autoland/io/dataset.hpp>
#include <autoland/io/detect_job.hpp>
#include <autoland/io/pictures.hpp>
#include <autoland/io/sites_json.hpp>

#include <algorithm>

namespace autoland::io {

namespace fs = std::filesystem;

std::vector<DetectSummary> runDetectJob(const DetectJob& job, const DetectProgress& progress) {
  const DatasetReader reader(job.dataset);
  std::vector<std::string> scenes = job.scenes.empty() ? reader.info().scenes : job.scenes;
  for (const std::string& s : scenes) {
    const auto& known = reader.info().scenes;
    if (std::find(known.begin(), known.end(), s) == known.end()) {
      throw IoError("scene '" + s + "' is not in " + (job.dataset / "dataset.json").string());
    }
  }
  if (job.max_frames < 0) throw std::invalid_argument("max_frames must be >= 0");
  // Built before any output is written, so that a bad method or parameter leaves nothing behind.
  std::unique_ptr<Detector> detector = detectorRegistry().create(job.method, job.config);
  ensureWritableDirectory(job.out);

  const double min_safe = paramOr(detector->params(), "threshold", 0.0);

  std::vector<DetectSummary> summaries;
  for (const std::string& scene : scenes) {
    std::vector<FrameRecord> frames = reader.frames(scene);
    if (job.max_frames > 0 && static_cast<int>(frames.size()) > job.max_frames) frames.resize(job.max_frames);
    const fs::path scene_out = job.out / scene;
    ensureWritableDirectory(scene_out);
    const fs::path pictures = scene_out / "pictures";
    if (job.save_costmaps) ensureWritableDirectory(pictures);

    detector->reset();
    SequenceSites sequence(*detector, job.config.preset, scene);
    DetectSummary summary;
    summary.scene_id = scene;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (progress) progress(scene, static_cast<int>(i), static_cast<int>(frames.size()));
      const FrameRecord& rec = frames[i];
      DetectorFrame frame;
      frame.frame_id = rec.frame_id;
      frame.depth_m = reader.loadDepth(scene, rec);
      frame.camera = reader.info().camera;
      frame.T_W_C = rec.T_W_C;
      frame.rgb = reader.loadRgb(scene, rec);  // a learned detector reads the texture (hinzmann)
      DetectorOutput out = detector->process(frame);
      summary.candidates += out.candidates.size();
      if (job.save_costmaps) {
        for (const NamedMap& m : out.maps) {
          writePng(pictures / (rec.frame_id + "_" + m.name + ".png"), colourizeMap(m.map, out.valid));
        }
        writePng(pictures / (rec.frame_id + "_candidates.png"),
                 drawCandidates(frame.rgb, frame.depth_m, frame.camera, out.candidates, detector->uavRadius()));
      }
      sequence.add(rec.frame_id, std::move(out.candidates));
    }
    const SitesDocument& doc = sequence.finish(job.remote_station_W, min_safe);
    summary.sites_json = scene_out / "sites.json";
    writeFileAtomic(summary.sites_json, sitesToJson(doc));
    summary.frames = static_cast<int>(frames.size());
    summary.sites = sequence.sites().size();
    summary.clusters = doc.clusters.size();
    if (job.save_costmaps) summary.pictures_dir = pictures;
    summaries.push_back(summary);
  }
  return summaries;
}

}  // namespace autoland::io
