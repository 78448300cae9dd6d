// The dataset format of docs/conventions.md ("Dataset on disk", version 1): reader and writer.
// Readers accept unknown extra keys and any dataset that has at least depth per frame. Every malformed
// input gives one IoError that names the file (and the line of frames.jsonl) and what is wrong.
// Reader and writer are not thread-safe; use one per thread.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/io/sensor_description.hpp>
#include <autoland/core/frame_images.hpp>
#include <autoland/base/errors.hpp>
#include <autoland/core/depth_noise.hpp>
#include <autoland/core/detector.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace autoland::io {

// Version 2 added the stereo rig, the rgb_right and depth_stereo modalities and T_W_C_est (docs/
// conventions.md says what a version-1 reader sees). Version 1 datasets are read as before.
inline constexpr int kDatasetFormatVersion = 2;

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
  // The state estimator's pose (VIO fused with GPS), when the dataset has estimates; its flight time and
  // the distance flown to the view along the render's camera path.
  bool has_estimate = false;
  Eigen::Isometry3d T_W_C_est = Eigen::Isometry3d::Identity();
  double time_s = 0.0;
  double distance_m = 0.0;
  // modality -> file: rgb, depth, depth_png, normals, semantic, instance, rgb_right, depth_stereo
  std::map<std::string, FileEntry> files;
};

// p<position, 5 digits>_h<height m, 2 digits>_t<tilt deg, 2 digits>_y<pan deg, 3 digits>.
std::string makeFrameId(int position, double height_m, double tilt_deg, double pan_deg);

// The record of one view of a sweep (files still empty): its id, position, placement and pose.
FrameRecord viewRecord(int position, double x_m, double y_m, double height_m, double tilt_deg, double pan_deg,
                       const Eigen::Isometry3d& T_W_C);

struct DatasetInfo {
  std::filesystem::path root;
  int version = 0;
  std::string generator;
  PinholeCamera camera;
  std::vector<std::string> scenes;
  SensorDescription sensor;     // the rig, the stereo matcher and its model, the depth noise (sensor_description.hpp)
  bool pose_estimates = false;  // frames carry T_W_C_est
};

// What a detector is given of a frame (`--depth truth|stereo`, `--pose truth|estimated`).
struct FrameSource {
  enum class Depth { kTruth, kStereo } depth = Depth::kTruth;
  enum class Pose { kTruth, kEstimated } pose = Pose::kTruth;
  // The stereo depth's disparity noise (px) as the user gives it (--sigma-d); 0: the dataset's stereo.model.sigma_d_px.
  double sigma_d_px = 0.0;
  // "truth" or "stereo", "truth" or "estimated"; std::invalid_argument on anything else.
  static FrameSource parse(const std::string& depth, const std::string& pose);
  std::string depthName() const { return depth == Depth::kStereo ? "stereo" : "truth"; }
  std::string poseName() const { return pose == Pose::kEstimated ? "estimated" : "truth"; }
  std::string label() const { return "depth " + depthName() + ", pose " + poseName(); }
  bool truth() const { return depth == Depth::kTruth && pose == Pose::kTruth; }
};

class DatasetReader {
 public:
  // Reads and checks <root>/dataset.json.
  explicit DatasetReader(const std::filesystem::path& root);

  const DatasetInfo& info() const { return info_; }
  std::filesystem::path sceneDir(const std::string& scene_id) const { return info_.root / scene_id; }

  // Every frame of a scene, in file order, from <scene>/frames.jsonl. A frame_id listed twice is refused
  // (IoError naming both lines), unless the caller lists duplicates to report them itself (verify).
  enum class Duplicates { kRefuse, kList };
  std::vector<FrameRecord> frames(const std::string& scene_id, Duplicates duplicates = Duplicates::kRefuse) const;

  // Planar depth in metres (CV_32FC1) from the EXR, or from the 16-bit PNG (mm) when there is no EXR.
  // Checks that the file decodes to the intrinsics' size.
  cv::Mat loadDepth(const std::string& scene_id, const FrameRecord& frame) const;
  // RGB (CV_8UC3, RGB order), or an empty Mat when the frame has none.
  cv::Mat loadRgb(const std::string& scene_id, const FrameRecord& frame) const;
  // The stereo camera's depth (CV_32FC1 metres, 0 = no measurement); IoError when the frame has none.
  cv::Mat loadStereoDepth(const std::string& scene_id, const FrameRecord& frame) const;
  // What a detector takes of a frame: the depth and pose the source selects, its RGB when it has one,
  // the intrinsics.
  // The frame's depth_sigma_m is the source's depthNoise() at each valid pixel (empty for exact depth).
  DetectorFrame loadFrame(const std::string& scene_id, const FrameRecord& frame, const FrameSource& source = {}) const;
  // What the frame's depth_m (the source's depth) carries with it: its depth_sigma_m (the source's depthNoise, empty
  // for exact depth) and depth_outliers (stereo depth). loadFrame's; for a frame whose depth was swapped for another
  // source's.
  void describeDepth(DetectorFrame& f, const FrameSource& source) const;
  // The noise of the depth the source selects: stereo depth, sigma_d / (f b) of the rig (sigma_d the source's, else
  // dataset.json's stereo.model.sigma_d_px; checkSource refuses a dataset that has neither); the rendered depth,
  // depth_noise's k (0 when exact).
  DepthNoise depthNoise(const FrameSource& source) const;
  // The pose the source selects: T_W_C, or T_W_C_est (IoError naming the frame when it has none).
  Eigen::Isometry3d pose(const std::string& scene_id, const FrameRecord& frame, const FrameSource& source) const;
  // One line (IoError) when the dataset cannot give what the source selects: `--depth stereo` on a
  // dataset without stereo depth or without the noise of its stereo depth (stereo.model.sigma_d_px, unless the
  // source gives sigma_d_px), `--pose estimated` on one without estimates.
  void checkSource(const FrameSource& source) const;
  // Class ids (CV_8UC1), or an empty Mat when the frame has none.
  cv::Mat loadSemantic(const std::string& scene_id, const FrameRecord& frame) const;

 private:
  // A frame's image of one modality, decoded and checked for its type and the intrinsics' size; an empty
  // Mat when the frame has none.
  cv::Mat loadImage(const std::string& scene_id, const FrameRecord& frame, const char* modality, const char* what,
                    int imread_flags, int type) const;
  DatasetInfo info_;
};

// One frame's files, encoded in memory (PNG, EXR) with their hashes: the expensive part, safe to run
// on several threads at once.
struct EncodedFrame {
  FrameRecord record;  // with files filled in
  std::vector<std::pair<std::string, std::vector<unsigned char>>> payloads;  // relative path, bytes
};
EncodedFrame encodeFrame(const FrameRecord& meta, const FrameImages& images);

// The frames.jsonl line of a record, and its poses.txt line.
std::string frameLine(const FrameRecord& record);
std::string poseLine(const FrameRecord& record);

// Sorted frame_ids of the complete lines of a manifest; a torn last line (an interrupted append) is cut
// off the file. Missing file: empty.
std::vector<std::string> repairManifest(const std::filesystem::path& manifest);

class DatasetWriter {
 public:
  // Creates root and writes dataset.json: the intrinsics, the sensor's description (sensor_json.hpp: rig, stereo,
  // depth_noise), then the keys of extra_json, a JSON object (sweep, seed, renderer settings, ...). Scenes already
  // listed in an existing dataset.json are kept.
  DatasetWriter(const std::filesystem::path& root, const PinholeCamera& camera, const std::string& generator,
                const SensorDescription& sensor, const std::string& extra_json);

  // Starts a scene: its directories, scene.json (the recipe), and its manifest: frames.jsonl and
  // poses.txt, or frames.<tag>.jsonl and poses.<tag>.txt for a shard (tag e.g. "shard-2-of-4"). With
  // resume the manifest is kept (a torn last line cut off) and the ids of its frames are returned;
  // without, it starts empty.
  std::vector<std::string> beginScene(const std::string& scene_id, const std::string& scene_json,
                                      bool resume = false, const std::string& tag = "");

  // Writes the frame's files (temporary name, then rename). Thread-safe for different frames.
  void writeFiles(const EncodedFrame& frame) const;
  // Appends the frame's line to poses and, last, to the frames manifest: call once its files are written,
  // from one thread, in the order the manifest should list the frames.
  void listFrame(const EncodedFrame& frame);
  // writeFiles + listFrame. Returns the record.
  FrameRecord commitFrame(const EncodedFrame& frame);
  // encodeFrame + commitFrame.
  FrameRecord writeFrame(const FrameRecord& meta, const FrameImages& images);

 private:
  void writeManifest() const;
  std::filesystem::path root_;
  PinholeCamera camera_;
  std::string generator_;
  SensorDescription sensor_;
  std::string extra_json_;
  std::vector<std::string> scenes_;
  std::string scene_;
  std::string tag_;
};

// Joins the shard manifests of every scene (frames.shard-*.jsonl, poses.shard-*.txt) into frames.jsonl and
// poses.txt in frame_id order, refusing a frame listed twice; then removes the shard manifests. Returns
// the number of frames. Throws IoError.
std::size_t mergeShards(const std::filesystem::path& root);

// `autoland dataset verify`: every listed file exists with its size and hash, decodes, and has the right
// size and type; missing, extra, corrupt and duplicated frames, unmerged shards and stray temporary files
// are reported. Empty = the dataset is whole.
std::vector<std::string> verifyDataset(const std::filesystem::path& root);

}  // namespace autoland::io
