// The paper's four costmaps (Mittal et al., "Vision-based autonomous landing in catastrophe-struck
// environments", section "Landing Site Detection"), one function per stage so that each can be tested
// against its formula and timed on its own. All images are 640 x 480-sized cv::Mat in the camera's
// pixel grid; `valid` is CV_8UC1 (255 = valid pixel, see depth.hpp), `clean_m` is the depth with invalid
// pixels set to 0. Invalid pixels get 0 in every output and never enter a minimum or maximum.
// Functions are reentrant; outputs are (re)allocated with cv::Mat::create, so buffers are reused.
#pragma once

#include <autoland/core/camera.hpp>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace autoland {

// J_DE = -D^2 (eq. 1): the axial noise of a depth measurement grows with the square of the depth.
void depthAccuracyRaw(const cv::Mat& clean_m, const cv::Mat& valid, cv::Mat& J_DE_raw);

// Metric depth discontinuities by Canny on the depth itself (no 8-bit quantisation). The gradient is
// the 3x3 Sobel response scaled so that a depth step of h metres between two pixels reads h; the
// hysteresis thresholds are in metres. Pixels next to invalid pixels see a step to 0 and become edges.
// edges: CV_8UC1, 255 at an edge.
void depthEdges(const cv::Mat& clean_m, double canny_low_m, double canny_high_m, cv::Mat& edges);

// The two steps of depthEdges. depthGradient: the 3x3 Sobel responses with replicated borders in millimetres
// of step, rounded to CV_16SC1 (what cv::Sobel in float and a conversion to 16 bits give, to within one unit
// where float rounding differs). cannyFromGradient: non-maximum suppression and hysteresis with the L2
// gradient, thresholds in the gradient's units; the same edges as cv::Canny(dx, dy, ..., true), without
// allocating once a frame of the size has been seen.
void depthGradient(const cv::Mat& clean_m, cv::Mat& dx, cv::Mat& dy);
void cannyFromGradient(const cv::Mat& dx, const cv::Mat& dy, double low_threshold, double high_threshold,
                       cv::Mat& edges);

// The noise-aware edges (MittalParams::edge_noise_k): dx and dy divided at each pixel by
// max(1, per_sigma * sigma_m), so that Canny's thresholds on the result are the thresholds times that factor
// on the depth's gradient: an edge is a step larger than the noise. Pixels where sigma_m is 0 are unchanged.
void divideGradientByNoise(cv::Mat& dx, cv::Mat& dy, const cv::Mat& sigma_m, double per_sigma);

// J_FL before normalisation (eqs. 2-3): Euclidean distance in pixels from each valid pixel to the
// nearest edge pixel or invalid pixel (holes are hazards as well), capped at the image diagonal.
// border_is_edge also counts the pixels just outside the image as edges.
void flatnessRaw(const cv::Mat& edges, const cv::Mat& valid, bool border_is_edge,
                 cv::Mat& J_FL_px);

// Unit surface normals in the world frame by the average-3D-gradient method on the point image rotated
// into W: masked box means of the 3D points over window_px x window_px, then the cross product of the
// vertical and horizontal central differences of those means, oriented toward the camera.
// normals_W: CV_32FC3 (0 where invalid); normal_valid: CV_8UC1.
void surfaceNormalsWorld(const cv::Mat& clean_m, const cv::Mat& valid, const PinholeCamera& camera,
                         const Eigen::Matrix3d& R_W_C, int window_px, cv::Mat& normals_W,
                         cv::Mat& normal_valid);

// J_N = exp(-theta^2 / (2 theta_th^2)) (eqs. 4-5), theta = acos(n . z_W). 0 where the normal is invalid.
void steepnessScore(const cv::Mat& normals_W, const cv::Mat& normal_valid, double theta_th_rad,
                    cv::Mat& J_N);

// J_EC before normalisation: the Euclidean distance from the camera centre to each point, which the
// paper (after Park et al.) takes as proportional to the energy needed to fly there.
void energyRaw(const cv::Mat& clean_m, const cv::Mat& valid, const PinholeCamera& camera,
               cv::Mat& J_EC_raw);

// Min-max normalisation over valid pixels only: (x - min) / (max - min), or its complement
// (max - x) / (max - min) when lower_is_better. Invalid pixels get 0. When every valid pixel has the
// same value, each gets 1 (no pixel is worse than another). Returns false when no pixel is valid.
bool minMaxNormalize(const cv::Mat& raw, const cv::Mat& valid, bool lower_is_better, cv::Mat& out);

}  // namespace autoland
