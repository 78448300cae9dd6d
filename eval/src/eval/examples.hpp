// The report's example frames (internal to autoland::eval): which frames are shown, the pictures a shard
// writes for them under <shard>/examples/<scene>/<frame_id>/ (base.png, the frame under the marks;
// truth.jpg, the ground truth over it; entry<d>-map<k>.jpg, entry d's k-th map), and what the merge makes of
// them: each method's best site circled on the frame, and the JPEG bytes of the report's pictures.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/core/candidate.hpp>
#include <autoland/core/detector.hpp>
#include <autoland/eval/evaluate.hpp>
#include <autoland/io/dataset.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstddef>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace autoland::eval {

// The frames shown in the report, as (scene, frame_id): per scene its first frame at the smallest tilt,
// then per scene its first frame at the largest tilt, until `count`.
std::set<std::pair<std::string, std::string>> chooseExamples(
    const std::vector<std::pair<std::string, std::vector<io::FrameRecord>>>& scenes, int count);

// The picture under the marks (BGR): the frame's colours, or its depth in grey where it has none.
cv::Mat baseBgr(const cv::Mat& rgb, const cv::Mat& depth);
// The ground truth over a frame's picture (BGR): landable green, judged but not landable red, not judged
// (no depth, off the map) grey.
cv::Mat truthOverlay(const cv::Mat& bgr, const cv::Mat& mask, const cv::Mat& judged);
// A method's best site circled at the UAV's footprint, where it really is: its coordinates projected with
// the true pose (the detector may have placed it with a drifted one), at the site's own depth, in the
// method's colour. Nothing is drawn for a site behind the camera or outside the picture.
void markSite(cv::Mat& bgr, const Candidate& c, const Eigen::Isometry3d& T_W_C, const PinholeCamera& camera, double radius_m,
              const std::string& method);
// JPEG (quality 88) of the picture scaled to `width` columns.
std::vector<unsigned char> encodeJpeg(const cv::Mat& bgr, int width = 320);

// <shard_dir>/examples/<scene>/<frame_id>, and entry d's k-th map in it.
std::filesystem::path exampleDir(const std::filesystem::path& shard_dir, const std::string& scene, const std::string& frame_id);
std::filesystem::path exampleMapPath(const std::filesystem::path& dir, std::size_t entry, std::size_t k);

// The shard's side: base.png and truth.jpg of a frame (its picture, its ground-truth mask and the pixels
// the truth judges); and an entry's maps, each coloured over the pixels it is valid on (`valid`, or the
// pixels with depth where the detector gives none), returning their names.
void writeExampleFrame(const std::filesystem::path& dir, const DetectorFrame& frame, const cv::Mat& mask, const cv::Mat& judged);
std::vector<std::string> writeExampleMaps(const std::filesystem::path& dir, std::size_t entry, const DetectorOutput& out,
                                          const cv::Mat& input_depth);

// The merge's side: base.png (IoError when missing) and a picture file's bytes.
cv::Mat readExampleBase(const std::filesystem::path& dir);
std::vector<unsigned char> readPictureBytes(const std::filesystem::path& path);

}  // namespace autoland::eval
