#include <autoland/core/classes.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/json_codecs.hpp>
#include <autoland/io/sensor_json.hpp>
#include <autoland/io/pictures.hpp>

#include <autoland/base/files.hpp>
#include <autoland/json/json_file.hpp>
#include <autoland/io/hash.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace autoland::io {

namespace {
// A scene directory and its modalities' folders: what beginScene makes and where a killed writer leaves temporaries.
constexpr const char* kSceneFolders[] = {"", "rgb", "depth", "normals", "semantic", "instance", "rgb_right", "depth_stereo"};
}  // namespace

namespace fs = std::filesystem;
using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

std::string makeFrameId(int position, double height_m, double tilt_deg, double pan_deg) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "p%05d_h%02d_t%02d_y%03d", position,
                static_cast<int>(std::lround(height_m)), static_cast<int>(std::lround(tilt_deg)),
                static_cast<int>(std::lround(pan_deg)));
  return buf;
}

FrameRecord viewRecord(int position, double x_m, double y_m, double height_m, double tilt_deg, double pan_deg,
                       const Eigen::Isometry3d& T_W_C) {
  FrameRecord rec;
  rec.frame_id = makeFrameId(position, height_m, tilt_deg, pan_deg);
  rec.position = position;
  rec.x_m = x_m;
  rec.y_m = y_m;
  rec.height_m = height_m;
  rec.tilt_deg = tilt_deg;
  rec.pan_deg = pan_deg;
  rec.T_W_C = T_W_C;
  return rec;
}

namespace {

// A relative path that stays inside the scene directory.
fs::path insideScene(const fs::path& scene_dir, const std::string& rel, const std::string& where) {
  const fs::path p(rel);
  if (rel.empty() || p.is_absolute()) throw IoError(where + ": file path '" + rel + "' must be relative");
  for (const auto& part : p) {
    if (part == "..") throw IoError(where + ": file path '" + rel + "' leaves the scene directory");
  }
  return scene_dir / p;
}

// A frame's file, present and of the size its manifest lists (when it lists one): a file cut short by a
// killed write or a full disk is named here, before a decoder sees it.
fs::path listedFile(const fs::path& scene_dir, const FileEntry& e, const std::string& frame_id, const char* what) {
  const fs::path path = insideScene(scene_dir, e.path, "frame " + frame_id);
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw IoError(path.string() + ": " + what + " file is missing");
  if (e.bytes > 0 && size != e.bytes) {
    throw IoError(path.string() + ": " + std::to_string(size) + " bytes, frames.jsonl lists " + std::to_string(e.bytes) +
                  " (cut short or changed)");
  }
  return path;
}

// A row-major 4x4 rigid transform of 16 numbers.
Eigen::Isometry3d readRigid(const json& T, const std::string& where, const char* name) {
  const std::string what = std::string(name);
  if (!T.is_array() || T.size() != 16) throw IoError(where + ": " + what + " must be 16 numbers (row-major 4x4)");
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) {
    if (!T[i].is_number()) throw IoError(where + ": " + what + " must be 16 numbers (row-major 4x4)");
    M(i / 4, i % 4) = T[i].get<double>();
  }
  if (!M.allFinite()) throw IoError(where + ": " + what + " has a non-finite entry");
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if (!(R.transpose() * R).isIdentity(1e-4) || std::fabs(R.determinant() - 1.0) > 1e-4 ||
      !M.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1))) {
    throw IoError(where + ": " + what + " is not a rigid transform");
  }
  // A world frame is local to a site: a camera 10,000 km from its origin is a broken pose, and its points would
  // lose every centimetre to rounding.
  constexpr double kMaxTranslation = 1e7;
  if (M.topRightCorner<3, 1>().cwiseAbs().maxCoeff() > kMaxTranslation) {
    throw IoError(where + ": " + what + "'s translation is more than 10^7 m from the world's origin");
  }
  Eigen::Isometry3d out;
  out.matrix() = M;
  return out;
}

}  // namespace

FrameSource FrameSource::parse(const std::string& depth, const std::string& pose) {
  FrameSource s;
  if (depth == "stereo") {
    s.depth = Depth::kStereo;
  } else if (depth != "truth") {
    throw std::invalid_argument("--depth must be truth or stereo, got '" + depth + "'");
  }
  if (pose == "estimated") {
    s.pose = Pose::kEstimated;
  } else if (pose != "truth") {
    throw std::invalid_argument("--pose must be truth or estimated, got '" + pose + "'");
  }
  return s;
}

DatasetReader::DatasetReader(const fs::path& root) {
  const fs::path manifest = root / "dataset.json";
  const std::string where = manifest.string();
  if (!fs::exists(root)) throw IoError("dataset " + root.string() + " does not exist");
  if (!fs::exists(manifest)) throw IoError(where + ": no such file (is this an autoland dataset?)");
  const json j = parseJson(readTextFile(manifest), where);
  const int version = checkFormat(j, where, "autoland-dataset", kDatasetFormatVersion);
  info_.root = root;
  info_.version = version;
  if (j.contains("generator") && j.at("generator").is_string()) info_.generator = j.at("generator").get<std::string>();
  info_.camera = cameraFromJson(jsonKey(j, "intrinsics", where), where + " intrinsics");
  info_.sensor = sensorFromJson(j, where);
  info_.pose_estimates = j.contains("pose_estimates") && j.at("pose_estimates").is_object();
  const json& scenes = jsonKey(j, "scenes", where);
  if (!scenes.is_array() || scenes.empty()) throw IoError(where + ": 'scenes' must be a non-empty array");
  for (const json& s : scenes) {
    if (!s.is_string() || s.get<std::string>().empty()) throw IoError(where + ": every scene id must be a string");
    info_.scenes.push_back(s.get<std::string>());
  }
}

std::vector<FrameRecord> DatasetReader::frames(const std::string& scene_id, Duplicates duplicates) const {
  const fs::path dir = sceneDir(scene_id);
  const fs::path path = dir / "frames.jsonl";
  if (!fs::exists(path)) throw IoError(path.string() + ": no such file (scene '" + scene_id + "')");
  const std::string text = readTextFile(path);
  std::vector<FrameRecord> out;
  std::map<std::string, int> line_of;  // frame_id -> its line, to refuse one listed twice
  std::size_t start = 0;
  int line_no = 0;
  while (start < text.size()) {
    ++line_no;
    std::size_t end = text.find('\n', start);
    const std::string where = path.string() + ":" + std::to_string(line_no);
    if (end == std::string::npos) throw IoError(where + ": last line is not terminated (an interrupted write?)");
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const json j = parseJson(line, where);
    FrameRecord f;
    f.frame_id = jsonString(j, "frame_id", where);
    if (const auto [it, fresh] = line_of.emplace(f.frame_id, line_no); !fresh && duplicates == Duplicates::kRefuse) {
      throw IoError(where + ": frame_id '" + f.frame_id + "' is listed twice (first on line " + std::to_string(it->second) + ")");
    }
    if (j.contains("position") && j.at("position").is_number()) f.position = j.at("position").get<int>();
    auto opt = [&](const char* key, double* dst) {
      if (j.contains(key) && j.at(key).is_number()) *dst = j.at(key).get<double>();
    };
    opt("x_m", &f.x_m);
    opt("y_m", &f.y_m);
    opt("height_m", &f.height_m);
    opt("tilt_deg", &f.tilt_deg);
    opt("pan_deg", &f.pan_deg);
    f.T_W_C = readRigid(jsonKey(j, "T_W_C", where), where, "T_W_C");
    if (j.contains("T_W_C_est")) {
      f.T_W_C_est = readRigid(j.at("T_W_C_est"), where, "T_W_C_est");
      f.has_estimate = true;
    }
    opt("time_s", &f.time_s);
    opt("distance_m", &f.distance_m);
    const json& files = jsonKey(j, "files", where);
    if (!files.is_object()) throw IoError(where + ": 'files' must be an object");
    for (auto it = files.begin(); it != files.end(); ++it) {
      FileEntry e;
      e.path = jsonString(it.value(), "path", where + " files." + it.key());
      if (it.value().contains("bytes") && it.value().at("bytes").is_number_unsigned()) {
        e.bytes = it.value().at("bytes").get<std::uint64_t>();
      }
      if (it.value().contains("sha256") && it.value().at("sha256").is_string()) {
        e.sha256 = it.value().at("sha256").get<std::string>();
      }
      insideScene(dir, e.path, where);
      f.files[it.key()] = e;
    }
    if (!f.files.count("depth") && !f.files.count("depth_png")) {
      throw IoError(where + ": frame '" + f.frame_id + "' has no depth file");
    }
    out.push_back(std::move(f));
  }
  return out;
}

cv::Mat DatasetReader::loadDepth(const std::string& scene_id, const FrameRecord& frame) const {
  const bool exr = frame.files.count("depth") > 0;
  const FileEntry& e = exr ? frame.files.at("depth") : frame.files.at("depth_png");
  const fs::path path = listedFile(sceneDir(scene_id), e, frame.frame_id, "depth");
  checkImageHeader(path, info_.camera.width, info_.camera.height, "depth");
  cv::Mat raw = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (raw.empty()) throw IoError(path.string() + ": cannot decode the depth image (corrupt or not an image)");
  cv::Mat depth;
  if (raw.type() == CV_32FC1) {
    depth = raw;
  } else if (raw.type() == CV_16UC1) {
    raw.convertTo(depth, CV_32FC1, 1.0 / 1000.0);  // millimetres; 0 stays 0 = no measurement
  } else {
    throw IoError(path.string() + ": depth must be one channel of float32 (EXR) or uint16 millimetres (PNG), got " +
                  std::to_string(raw.channels()) + " channel(s) of type " + std::to_string(raw.depth()));
  }
  if (depth.cols != info_.camera.width || depth.rows != info_.camera.height) {
    throw IoError(path.string() + ": depth is " + std::to_string(depth.cols) + "x" + std::to_string(depth.rows) +
                  ", the intrinsics say " + std::to_string(info_.camera.width) + "x" +
                  std::to_string(info_.camera.height));
  }
  return depth;
}

cv::Mat DatasetReader::loadStereoDepth(const std::string& scene_id, const FrameRecord& frame) const {
  if (!frame.files.count("depth_stereo")) {
    throw IoError((sceneDir(scene_id) / "frames.jsonl").string() + ": frame " + frame.frame_id +
                  " has no stereo depth (render with --stereo sgbm or model)");
  }
  return loadImage(scene_id, frame, "depth_stereo", "stereo depth (float32, one channel)", cv::IMREAD_UNCHANGED, CV_32FC1);
}

void DatasetReader::checkSource(const FrameSource& source) const {
  const std::string where = (info_.root / "dataset.json").string();
  if (source.depth == FrameSource::Depth::kStereo && !info_.sensor.hasStereo()) {
    throw IoError(where + ": --depth stereo, but the dataset has no stereo depth (version " + std::to_string(info_.version) +
                  (info_.version < 2 ? ", before stereo" : ", rendered with --stereo none") + "; render with --stereo sgbm or model)");
  }
  if (!(source.sigma_d_px >= 0.0) || !std::isfinite(source.sigma_d_px)) {
    throw IoError("--sigma-d " + std::to_string(source.sigma_d_px) + " px: the disparity noise must be a positive number");
  }
  depthNoise(source);  // stereo depth without its noise is refused here too, before anything runs
  if (source.pose == FrameSource::Pose::kEstimated && !info_.pose_estimates) {
    throw IoError(where + ": --pose estimated, but the dataset has no pose estimates (version " + std::to_string(info_.version) +
                  (info_.version < 2 ? ", before estimates" : ", rendered with --pose-estimates off") + ")");
  }
}

DetectorFrame DatasetReader::loadFrame(const std::string& scene_id, const FrameRecord& frame, const FrameSource& source) const {
  DetectorFrame f;
  f.frame_id = frame.frame_id;
  f.depth_m = source.depth == FrameSource::Depth::kStereo ? loadStereoDepth(scene_id, frame) : loadDepth(scene_id, frame);
  f.rgb = loadRgb(scene_id, frame);  // a learned detector reads the texture (hinzmann)
  f.camera = info_.camera;
  f.T_W_C = pose(scene_id, frame, source);
  describeDepth(f, source);
  return f;
}

void DatasetReader::describeDepth(DetectorFrame& f, const FrameSource& source) const {
  f.depth_sigma_m = cv::Mat();
  const DepthNoise noise = depthNoise(source);
  if (!noise.exact()) depthSigmaMap(f.depth_m, DepthRange{}, noise, f.depth_sigma_m);
  f.depth_outliers = source.depth == FrameSource::Depth::kStereo;
}

DepthNoise DatasetReader::depthNoise(const FrameSource& source) const {
  if (source.depth == FrameSource::Depth::kStereo) {
    const double sigma_d = source.sigma_d_px > 0.0 ? source.sigma_d_px : info_.sensor.model.sigma_d_px;
    if (!(sigma_d > 0.0)) {
      throw IoError((info_.root / "dataset.json").string() + ": stereo.model.sigma_d_px is missing (the noise of its stereo depth); give it with --sigma-d PX");
    }
    return DepthNoise::fromRig(sigma_d, info_.camera.fx * info_.sensor.baseline_m());
  }
  return DepthNoise{info_.sensor.depth_noise_k_per_m.value_or(0.0)};
}

Eigen::Isometry3d DatasetReader::pose(const std::string& scene_id, const FrameRecord& frame, const FrameSource& source) const {
  if (source.pose == FrameSource::Pose::kTruth) return frame.T_W_C;
  if (!frame.has_estimate) {
    throw IoError((sceneDir(scene_id) / "frames.jsonl").string() + ": frame " + frame.frame_id + " has no T_W_C_est");
  }
  return frame.T_W_C_est;
}

cv::Mat DatasetReader::loadImage(const std::string& scene_id, const FrameRecord& frame, const char* modality, const char* what,
                                 int imread_flags, int type) const {
  const auto it = frame.files.find(modality);
  if (it == frame.files.end()) return {};
  const fs::path path = listedFile(sceneDir(scene_id), it->second, frame.frame_id, what);
  checkImageHeader(path, info_.camera.width, info_.camera.height, what);
  const cv::Mat img = cv::imread(path.string(), imread_flags);
  if (img.empty() || img.type() != type) throw IoError(path.string() + ": cannot decode the " + what + " image");
  if (img.cols != info_.camera.width || img.rows != info_.camera.height) {
    throw IoError(path.string() + ": " + what + " image is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                  ", the intrinsics say " + std::to_string(info_.camera.width) + "x" + std::to_string(info_.camera.height));
  }
  return img;
}

cv::Mat DatasetReader::loadRgb(const std::string& scene_id, const FrameRecord& frame) const {
  const cv::Mat bgr = loadImage(scene_id, frame, "rgb", "RGB", cv::IMREAD_COLOR, CV_8UC3);
  cv::Mat rgb;
  if (!bgr.empty()) cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

cv::Mat DatasetReader::loadSemantic(const std::string& scene_id, const FrameRecord& frame) const {
  return loadImage(scene_id, frame, "semantic", "class (uint8, one channel)", cv::IMREAD_UNCHANGED, CV_8UC1);
}

DatasetWriter::DatasetWriter(const fs::path& root, const PinholeCamera& camera, const std::string& generator,
                             const SensorDescription& sensor, const std::string& extra_json)
    : root_(root), camera_(camera), generator_(generator), sensor_(sensor), extra_json_(extra_json) {
  camera_.validate();
  ensureWritableDirectory(root_);
  const fs::path existing = root_ / "dataset.json";
  if (fs::exists(existing)) {
    try {
      const json j = json::parse(readTextFile(existing));
      if (j.contains("scenes") && j.at("scenes").is_array()) {
        for (const auto& s : j.at("scenes")) {
          if (s.is_string()) scenes_.push_back(s.get<std::string>());
        }
      }
    } catch (const std::exception&) {
      // An unreadable manifest is rewritten below.
    }
  }
  writeManifest();
}

void DatasetWriter::writeManifest() const {
  ojson j;
  j["format"] = "autoland-dataset";
  j["version"] = kDatasetFormatVersion;
  j["generator"] = generator_;
  j["intrinsics"] = cameraToJson(camera_);
  ojson classes = ojson::array();
  for (const ClassInfo& c : kClasses) {
    classes.push_back({{"id", c.id}, {"name", c.name}, {"color", {c.color[0], c.color[1], c.color[2]}}});
  }
  j["classes"] = classes;
  j["scenes"] = scenes_;
  j["encoding"] = {
      {"rgb", "8-bit sRGB PNG, 3 channels"},
      {"rgb_right", "8-bit sRGB PNG, 3 channels: the rig's right camera (see rig)"},
      {"depth_stereo", "float32 EXR, planar depth z_C in metres measured from the stereo pair, 0 = no measurement"},
      {"depth", "float32 EXR (PXR24: rounded to 24 bits, relative error <= 2^-16), planar depth z_C in metres, 0 = no hit"},
      {"depth_png", "uint16 PNG, millimetres, 0 = no hit or beyond 65.535 m"},
      {"normals", "uint16 RGB PNG, (n + 1) / 2 * 65535 of the unit normal in the camera frame, 0 = no hit"},
      {"semantic", "uint8 PNG, class ids"},
      {"instance", "uint16 PNG, instance ids of scene.json's objects, 0 = none"}};
  j["frames"] = {{"world", "z up, x east, y north"},
                 {"camera", "OpenCV optical: x right, y down, z forward"},
                 {"pose", "T_W_C maps camera points to world points"},
                 {"pose_estimate", "T_W_C_est: the state estimator's T_W_C (drifting VIO fused with GPS)"}};
  const ojson sensor = sensorToJson(sensor_);
  for (auto it = sensor.begin(); it != sensor.end(); ++it) j[it.key()] = it.value();
  if (!extra_json_.empty()) {
    const json extra = parseJson(extra_json_, "DatasetWriter extra metadata");
    for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  }
  writeFileAtomic(root_ / "dataset.json", j.dump(2) + "\n");
}

std::vector<std::string> repairManifest(const fs::path& manifest) {
  std::vector<std::string> ids;
  if (!fs::exists(manifest)) return ids;
  const std::string text = readTextFile(manifest);
  const std::size_t last_newline = text.rfind('\n');
  const std::size_t keep = last_newline == std::string::npos ? 0 : last_newline + 1;
  if (keep != text.size()) fs::resize_file(manifest, keep);  // a torn last line: the frame was not written
  std::size_t start = 0;
  while (start < keep) {
    const std::size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      const json j = json::parse(line);
      ids.push_back(j.at("frame_id").get<std::string>());
    } catch (const std::exception&) {
      throw IoError(manifest.string() + ": a line is not a frame record; remove the file to start over");
    }
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::vector<std::string> DatasetWriter::beginScene(const std::string& scene_id, const std::string& scene_json, bool resume,
                                                   const std::string& tag) {
  if (scene_id.empty() || scene_id.find('/') != std::string::npos || scene_id == "." || scene_id == "..") {
    throw IoError("DatasetWriter::beginScene: bad scene id '" + scene_id + "'");
  }
  const fs::path dir = root_ / scene_id;
  // A run killed mid-write left a temporary beside its target; this run rewrites that file whole.
  removeStaleTemporaries(root_);
  for (const char* sub : kSceneFolders) {
    ensureWritableDirectory(dir / sub);
    removeStaleTemporaries(dir / sub);
  }

  writeFileAtomic(dir / "scene.json", scene_json.empty() ? std::string("{}\n") : scene_json);
  scene_ = scene_id;
  tag_ = tag;
  const fs::path frames = dir / (tag.empty() ? "frames.jsonl" : "frames." + tag + ".jsonl");
  const fs::path poses = dir / (tag.empty() ? "poses.txt" : "poses." + tag + ".txt");
  std::vector<std::string> done;
  if (resume) {
    done = repairManifest(frames);
    if (!fs::exists(frames)) writeFileAtomic(frames, std::string());
    if (!fs::exists(poses)) writeFileAtomic(poses, std::string());
  } else {
    writeFileAtomic(frames, std::string());
    writeFileAtomic(poses, std::string());
  }
  if (std::find(scenes_.begin(), scenes_.end(), scene_id) == scenes_.end()) {
    scenes_.push_back(scene_id);
    writeManifest();
  }
  return done;
}

EncodedFrame encodeFrame(const FrameRecord& meta, const FrameImages& images) {
  EncodedFrame out;
  out.record = meta;
  out.record.files.clear();
  auto put = [&](const std::string& modality, const std::string& rel, std::vector<unsigned char> bytes) {
    out.record.files[modality] = FileEntry{rel, bytes.size(), sha256Hex(bytes.data(), bytes.size())};
    out.payloads.emplace_back(rel, std::move(bytes));
  };
  auto encode = [&](const std::string& ext, const cv::Mat& img, const std::vector<int>& params) {
    std::vector<unsigned char> buf;
    bool ok = false;
    try {
      ok = cv::imencode(ext, img, buf, params);
    } catch (const cv::Exception&) {
      ok = false;  // OpenCV's EXR encoder goes through a temporary file: a full disk ends here
    }
    if (!ok) throw IoError("cannot encode " + ext + " for frame " + meta.frame_id + " (disk full or write limit?)");
    return buf;
  };
  const std::string& id = meta.frame_id;
  const std::vector<int> png = {cv::IMWRITE_PNG_COMPRESSION, 1};
  const std::vector<int> exr = {cv::IMWRITE_EXR_TYPE, cv::IMWRITE_EXR_TYPE_FLOAT, cv::IMWRITE_EXR_COMPRESSION,
                                cv::IMWRITE_EXR_COMPRESSION_ZIP};
  const std::vector<int> exr_depth = {cv::IMWRITE_EXR_TYPE, cv::IMWRITE_EXR_TYPE_FLOAT, cv::IMWRITE_EXR_COMPRESSION,
                                      cv::IMWRITE_EXR_COMPRESSION_PXR24};
  // RGB in, BGR to OpenCV's PNG writer.
  auto putRgb = [&](const char* modality, const cv::Mat& rgb) {
    if (rgb.empty()) return;
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    put(modality, std::string(modality) + "/" + id + ".png", encode(".png", bgr, png));
  };
  putRgb("rgb", images.rgb);
  if (!images.depth_m.empty()) {
    // PXR24: float32 rounded to 24 bits (15 mantissa bits kept: relative error at most 2^-16, 0.5 mm at
    // 30 m), then compressed losslessly: a tenth of ZIP's size on rendered depth (docs/performance.md).
    put("depth", "depth/" + id + ".exr", encode(".exr", images.depth_m, exr_depth));
    cv::Mat mm(images.depth_m.size(), CV_16UC1);
    for (int v = 0; v < mm.rows; ++v) {
      for (int u = 0; u < mm.cols; ++u) {
        const float z = images.depth_m.at<float>(v, u);
        const double q = std::isfinite(z) && z > 0.0f ? std::round(z * 1000.0) : 0.0;
        mm.at<unsigned short>(v, u) = q > 65535.0 ? 0 : static_cast<unsigned short>(q);
      }
    }
    put("depth_png", "depth/" + id + ".png", encode(".png", mm, png));
  }
  putRgb("rgb_right", images.rgb_right);
  if (!images.depth_stereo_m.empty()) put("depth_stereo", "depth_stereo/" + id + ".exr", encode(".exr", images.depth_stereo_m, exr));
  if (!images.normals_C.empty()) {
    cv::Mat n16(images.normals_C.size(), CV_16UC3);
    for (int v = 0; v < n16.rows; ++v) {
      for (int u = 0; u < n16.cols; ++u) {
        const cv::Vec3f n = images.normals_C.at<cv::Vec3f>(v, u);
        const bool hit = images.depth_m.empty() || images.depth_m.at<float>(v, u) > 0.0f;
        cv::Vec3w o(0, 0, 0);
        if (hit) {
          // Stored R, G, B = x, y, z; OpenCV writes BGR, so the channels go in reversed.
          for (int k = 0; k < 3; ++k) o[2 - k] = cv::saturate_cast<unsigned short>(std::lround((n[k] + 1.0) * 0.5 * 65535.0));
        }
        n16.at<cv::Vec3w>(v, u) = o;
      }
    }
    put("normals", "normals/" + id + ".png", encode(".png", n16, png));
  }
  if (!images.semantic.empty()) put("semantic", "semantic/" + id + ".png", encode(".png", images.semantic, png));
  if (!images.instance.empty()) {
    cv::Mat inst16;
    images.instance.convertTo(inst16, CV_16UC1);  // saturates above 65535 instances
    put("instance", "instance/" + id + ".png", encode(".png", inst16, png));
  }
  return out;
}

std::string frameLine(const FrameRecord& rec) {
  const Eigen::Matrix4d M = rec.T_W_C.matrix();
  const Eigen::Quaterniond q(rec.T_W_C.linear());
  ojson line;
  line["frame_id"] = rec.frame_id;
  line["position"] = rec.position;
  line["x_m"] = rec.x_m;
  line["y_m"] = rec.y_m;
  line["height_m"] = rec.height_m;
  line["tilt_deg"] = rec.tilt_deg;
  line["pan_deg"] = rec.pan_deg;
  ojson T = ojson::array();
  for (int i = 0; i < 16; ++i) T.push_back(M(i / 4, i % 4));
  line["T_W_C"] = T;
  line["q_W_C"] = {q.x(), q.y(), q.z(), q.w()};
  if (rec.has_estimate) {
    const Eigen::Matrix4d E = rec.T_W_C_est.matrix();
    ojson Te = ojson::array();
    for (int i = 0; i < 16; ++i) Te.push_back(E(i / 4, i % 4));
    line["T_W_C_est"] = Te;
    line["time_s"] = rec.time_s;
    line["distance_m"] = rec.distance_m;
  }
  ojson files = ojson::object();
  for (const auto& [modality, e] : rec.files) files[modality] = {{"path", e.path}, {"bytes", e.bytes}, {"sha256", e.sha256}};
  line["files"] = files;
  return line.dump();
}

std::string poseLine(const FrameRecord& rec) {
  const Eigen::Quaterniond q(rec.T_W_C.linear());
  const Eigen::Vector3d t = rec.T_W_C.translation();
  char pose[256];
  std::snprintf(pose, sizeof(pose), "%s %.9g %.9g %.9g %.9g %.9g %.9g %.9g", rec.frame_id.c_str(), t.x(), t.y(), t.z(),
                q.x(), q.y(), q.z(), q.w());
  return pose;
}

void DatasetWriter::writeFiles(const EncodedFrame& frame) const {
  if (scene_.empty()) throw IoError("DatasetWriter::writeFiles: no scene begun");
  const fs::path dir = root_ / scene_;
  for (const auto& [rel, bytes] : frame.payloads) writeFileAtomic(dir / rel, bytes.data(), bytes.size());
}

FrameRecord DatasetWriter::commitFrame(const EncodedFrame& frame) {
  writeFiles(frame);
  listFrame(frame);
  return frame.record;
}

void DatasetWriter::listFrame(const EncodedFrame& frame) {
  if (scene_.empty()) throw IoError("DatasetWriter::listFrame: no scene begun");
  const fs::path dir = root_ / scene_;
  appendLineDurable(dir / (tag_.empty() ? "poses.txt" : "poses." + tag_ + ".txt"), poseLine(frame.record));
  // Last: a frame counts as written only once its line is in the frames manifest.
  appendLineDurable(dir / (tag_.empty() ? "frames.jsonl" : "frames." + tag_ + ".jsonl"), frameLine(frame.record));
}

FrameRecord DatasetWriter::writeFrame(const FrameRecord& meta, const FrameImages& images) {
  return commitFrame(encodeFrame(meta, images));
}

std::size_t mergeShards(const fs::path& root) {
  const DatasetReader reader(root);
  std::size_t total = 0;
  for (const std::string& scene : reader.info().scenes) {
    const fs::path dir = root / scene;
    for (const char* sub : kSceneFolders) {
      removeStaleTemporaries(dir / sub);  // a killed shard's or merge's half-written files
    }
    std::vector<fs::path> frame_files, pose_files;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("frames.shard-", 0) == 0 && e.path().extension() == ".jsonl") frame_files.push_back(e.path());
      if (name.rfind("poses.shard-", 0) == 0 && e.path().extension() == ".txt") pose_files.push_back(e.path());
    }
    if (frame_files.empty()) continue;
    std::map<std::string, std::string> frames, poses;
    for (const fs::path& f : frame_files) {
      repairManifest(f);
      const std::string text = readTextFile(f);
      std::size_t start = 0;
      while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        const std::string line = text.substr(start, end - start);
        start = end + 1;
        if (line.empty()) continue;
        const std::string id = jsonString(parseJson(line, f.string()), "frame_id", f.string());
        if (!frames.emplace(id, line).second) throw IoError(f.string() + ": frame " + id + " is listed by two shards");
      }
    }
    for (const fs::path& f : pose_files) {
      const std::string text = readTextFile(f);
      std::size_t start = 0;
      while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        if (end == std::string::npos) break;  // a torn pose line belongs to an unlisted frame
        const std::string line = text.substr(start, end - start);
        start = end + 1;
        poses.emplace(line.substr(0, line.find(' ')), line);
      }
    }
    std::string frames_text, poses_text;
    for (const auto& [id, line] : frames) {
      frames_text += line + "\n";
      const auto it = poses.find(id);
      if (it == poses.end()) throw IoError(dir.string() + ": frame " + id + " has no pose line");
      poses_text += it->second + "\n";
    }
    const std::string old_frames = fs::exists(dir / "frames.jsonl") ? readTextFile(dir / "frames.jsonl") : std::string();
    if (!old_frames.empty()) throw IoError(dir.string() + ": frames.jsonl is not empty; merge into a fresh dataset");
    writeFileAtomic(dir / "poses.txt", poses_text);
    writeFileAtomic(dir / "frames.jsonl", frames_text);
    for (const fs::path& f : frame_files) fs::remove(f);
    for (const fs::path& f : pose_files) fs::remove(f);
    total += frames.size();
  }
  return total;
}

}  // namespace autoland::io
