// The dataset format of docs/conventions.md ("Dataset on disk", version 1): reader and writer.
// Readers accept unknown extra keys and any dataset that has at least depth per frame. Every malformed
// input gives one IoError that names the file (and the line of frames.jsonl) and what is wrong.
// Reader and writer are not thread-safe; use one per thread.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/io/files.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace autoland::io {

inline constexpr int kDatasetFormatVersion = 1;

struct FileEntry {
  std::string path;  // relative to the scene directory
  std::uint64_t bytes = 0;
  std::string sha256;
};

struct FrameRecord {
  std::string frame_id;
  int position = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  double height_m = 0.0;
  double tilt_deg = 0.0;
  double pan_deg = 0.0;
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
  std::map<std::string, FileEntry> files;  // modality -> file: rgb, depth, depth_png, normals, semantic
};

// p<position, 5 digits>_h<height m, 2 digits>_t<tilt deg, 2 digits>_y<pan deg, 3 digits>.
std::string makeFrameId(int position, double height_m, double tilt_deg, double pan_deg);

struct DatasetInfo {
  std::filesystem::path root;
  int version = 0;
  std::string generator;
  PinholeCamera camera;
  std::vector<std::string> scenes;
};

class DatasetReader {
 public:
  // Reads and checks <root>/dataset.json.
  explicit DatasetReader(const std::filesystem::path& root);

  const DatasetInfo& info() const { return info_; }
  std::filesystem::path sceneDir(const std::string& scene_id) const { return info_.root / scene_id; }

  // Every frame of a scene, in file order, from <scene>/frames.jsonl.
  std::vector<FrameRecord> frames(const std::string& scene_id) const;

  // Planar depth in metres (CV_32FC1) from the EXR, or from the 16-bit PNG (mm) when there is no EXR.
  // Checks that the file decodes to the intrinsics' size.
  cv::Mat loadDepth(const std::string& scene_id, const FrameRecord& frame) const;
  // RGB (CV_8UC3, RGB order), or an empty Mat when the frame has none.
  cv::Mat loadRgb(const std::string& scene_id, const FrameRecord& frame) const;

 private:
  DatasetInfo info_;
};

// What one frame's files hold; empty images are not written.
struct FrameImages {
  cv::Mat rgb;        // CV_8UC3, RGB order
  cv::Mat depth_m;    // CV_32FC1 planar depth, 0 = no hit (written as EXR and as 16-bit mm PNG)
  cv::Mat normals_C;  // CV_32FC3 unit normals in the camera frame
  cv::Mat semantic;   // CV_8UC1 class ids
};

class DatasetWriter {
 public:
  // Creates root and writes dataset.json. extra_json is a JSON object whose keys are added to
  // dataset.json (sweep, seed, renderer settings, ...).
  DatasetWriter(const std::filesystem::path& root, const PinholeCamera& camera,
                const std::string& generator, const std::string& extra_json);

  // Starts a scene: its directory, scene.json (the recipe) and an empty frames.jsonl and poses.txt.
  void beginScene(const std::string& scene_id, const std::string& scene_json);

  // Writes every image of the frame (temporary name, then rename), then appends the frame's line to
  // frames.jsonl and poses.txt. Returns the record with the files' sizes and hashes.
  FrameRecord writeFrame(const FrameRecord& meta, const FrameImages& images);

 private:
  void writeManifest() const;
  std::filesystem::path root_;
  PinholeCamera camera_;
  std::string generator_;
  std::string extra_json_;
  std::vector<std::string> scenes_;
  std::string scene_;
};

}  // namespace autoland::io
