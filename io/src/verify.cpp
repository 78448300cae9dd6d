#include <autoland/base/files.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/pictures.hpp>
#include <autoland/io/hash.hpp>

#include <opencv2/imgcodecs.hpp>

#include <map>
#include <set>

namespace autoland::io {

namespace fs = std::filesystem;

namespace {

// Expected OpenCV type of each modality's file.
int expectedType(const std::string& modality) {
  if (modality == "rgb" || modality == "rgb_right") return CV_8UC3;
  if (modality == "depth_stereo") return CV_32FC1;
  if (modality == "depth") return CV_32FC1;
  if (modality == "depth_png") return CV_16UC1;
  if (modality == "normals") return CV_16UC3;
  if (modality == "semantic") return CV_8UC1;
  if (modality == "instance") return CV_16UC1;
  return -1;
}

}  // namespace

std::vector<std::string> verifyDataset(const fs::path& root) {
  std::vector<std::string> problems;
  std::unique_ptr<io::DatasetReader> reader;
  try {
    reader = std::make_unique<io::DatasetReader>(root);
  } catch (const std::exception& e) {
    return {e.what()};
  }
  const PinholeCamera cam = reader->info().camera;
  for (const std::string& scene : reader->info().scenes) {
    const fs::path dir = reader->sceneDir(scene);
    if (!fs::exists(dir / "scene.json")) problems.push_back(dir.string() + ": scene.json is missing");
    std::vector<io::FrameRecord> frames;
    try {
      frames = reader->frames(scene, DatasetReader::Duplicates::kList);
    } catch (const std::exception& e) {
      problems.push_back(e.what());
      continue;
    }
    std::set<std::string> listed_files;
    std::map<std::string, int> seen;
    for (const io::FrameRecord& f : frames) {
      if (++seen[f.frame_id] == 2) problems.push_back(dir.string() + ": frame " + f.frame_id + " is listed more than once");
      for (const auto& [modality, e] : f.files) {
        const fs::path p = dir / e.path;
        listed_files.insert(fs::path(e.path).lexically_normal().string());
        const std::string where = "frame " + f.frame_id + " " + modality + " (" + p.string() + ")";
        if (!fs::exists(p)) {
          problems.push_back(where + ": missing");
          continue;
        }
        const auto size = fs::file_size(p);
        if (size != e.bytes) {
          problems.push_back(where + ": " + std::to_string(size) + " bytes, listed " + std::to_string(e.bytes) + " (truncated?)");
          continue;
        }
        const std::string bytes = readTextFile(p);
        if (sha256Hex(bytes.data(), bytes.size()) != e.sha256) {
          problems.push_back(where + ": sha256 differs from the listed one (corrupt)");
          continue;
        }
        try {
          const cv::Size declared = imageHeaderSize(bytes.substr(0, 64 * 1024), p.string());
          if (declared.width != cam.width || declared.height != cam.height) {
            problems.push_back(where + ": " + std::to_string(declared.width) + "x" + std::to_string(declared.height) + ", expected " +
                               std::to_string(cam.width) + "x" + std::to_string(cam.height));
            continue;
          }
        } catch (const IoError& e) {
          problems.push_back(where + ": " + e.what());
          continue;
        }
        const cv::Mat img = cv::imdecode(std::vector<unsigned char>(bytes.begin(), bytes.end()), cv::IMREAD_UNCHANGED);
        if (img.empty()) {
          problems.push_back(where + ": does not decode");
          continue;
        }
        const int type = expectedType(modality);
        if (type >= 0 && img.type() != type) problems.push_back(where + ": wrong pixel type " + std::to_string(img.type()));
        if (img.cols != cam.width || img.rows != cam.height) {
          problems.push_back(where + ": " + std::to_string(img.cols) + "x" + std::to_string(img.rows) + ", expected " +
                             std::to_string(cam.width) + "x" + std::to_string(cam.height));
        }
      }
    }
    // Files nobody lists: leftovers of a killed run, or frames whose lines were lost.
    for (const char* sub : {"rgb", "depth", "normals", "semantic", "instance", "rgb_right", "depth_stereo"}) {
      if (!fs::exists(dir / sub)) continue;
      for (const auto& entry : fs::directory_iterator(dir / sub)) {
        const std::string rel = (fs::path(sub) / entry.path().filename()).string();
        const std::string name = entry.path().filename().string();
        if (name.find(".tmp.") != std::string::npos) {
          problems.push_back(entry.path().string() + ": a temporary file left by an interrupted write");
        } else if (!listed_files.count(rel)) {
          problems.push_back(entry.path().string() + ": extra file, listed by no frame");
        }
      }
    }
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("frames.shard-", 0) == 0) problems.push_back(entry.path().string() + ": unmerged shard manifest (run autoland dataset merge)");
    }
    if (frames.empty()) problems.push_back(dir.string() + ": no frames");
  }
  return problems;
}

}  // namespace autoland::io
