// Pictures for people: costmaps coloured as in the paper's figures (blue low, red high) and candidates
// drawn on the image.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/core/candidate.hpp>

#include <opencv2/core.hpp>

#include <filesystem>
#include <vector>

namespace autoland::io {

// A CV_32FC1 map in [0, 1] as a BGR picture with the jet colour map; pixels where valid is 0 are black.
cv::Mat colourizeMap(const cv::Mat& map01, const cv::Mat& valid);

// Candidates as circles of the UAV's footprint (radius projected at each candidate's depth), the best
// one thicker, on rgb (CV_8UC3, RGB order) or, when rgb is empty, on a grey picture of the depth.
// Returns BGR.
cv::Mat drawCandidates(const cv::Mat& rgb, const cv::Mat& depth_m, const PinholeCamera& camera,
                       const std::vector<Candidate>& candidates, double uav_radius_m);

// PNG through writeFileAtomic; image in OpenCV's BGR order.
void writePng(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace autoland::io
