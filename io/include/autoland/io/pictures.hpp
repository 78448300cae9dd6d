// Pictures for people: costmaps coloured as in the paper's figures (blue low, red high) and candidates
// drawn on the image.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/core/candidate.hpp>

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace autoland::io {

// A CV_32FC1 map in [0, 1] as a BGR picture with the jet colour map; pixels where valid is 0 are black.
cv::Mat colourizeMap(const cv::Mat& map01, const cv::Mat& valid);

// Candidates as circles of the UAV's footprint (radius projected at each candidate's depth), the best
// one thicker, on rgb (CV_8UC3, RGB order) or, when rgb is empty, on a grey picture of the depth.
// Returns BGR.
cv::Mat drawCandidates(const cv::Mat& rgb, const cv::Mat& depth_m, const PinholeCamera& camera,
                       const std::vector<Candidate>& candidates, double uav_radius_m);

// The width and height a PNG or OpenEXR file declares in its header, read from the formats' specifications before
// any decoder sees the file: OpenCV allocates whatever size a header claims (up to 2^30 pixels) before it
// decodes a row, so a reader checks the size first. head is the file's first bytes (64 KiB hold any header
// autoland writes); IoError naming `where` when they are neither format, a multi-part EXR, cut short, or an EXR
// attribute claims more bytes than follow it (OpenEXR allocates whatever an attribute claims).
cv::Size imageHeaderSize(const std::string& head, const std::string& where);
// The same for a file: IoError unless it declares width x height.
void checkImageHeader(const std::filesystem::path& path, int width, int height, const std::string& what);

// PNG through writeFileAtomic; image in OpenCV's BGR order.
void writePng(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace autoland::io
