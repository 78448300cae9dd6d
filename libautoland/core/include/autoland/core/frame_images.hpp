// The images of one view as every renderer makes them and the dataset writer stores them (docs/
// conventions.md, "Dataset on disk"). Empty images are absent modalities.
#pragma once

#include <opencv2/core.hpp>

namespace autoland {

struct FrameImages {
  cv::Mat rgb;        // CV_8UC3, RGB order, sRGB
  cv::Mat depth_m;    // CV_32FC1 planar depth z_C in metres, 0 = no hit
  cv::Mat normals_C;  // CV_32FC3 unit normals in the camera frame, facing the camera; 0 = no hit
  cv::Mat semantic;   // CV_8UC1 class ids, Sky (3) where no hit
  cv::Mat instance;   // CV_32SC1 instance ids, 0 where no hit
  // The stereo camera (docs/stereo.md), when the view has one:
  cv::Mat rgb_right;       // CV_8UC3, the rig's right camera, RGB order
  cv::Mat depth_stereo_m;  // CV_32FC1 planar depth measured from the pair, 0 = no measurement

  enum class Colour { kWith, kWithout };
  // Every image at width x height with its type (reusing the buffers when they fit), RGB unless without.
  void create(int width, int height, Colour colour = Colour::kWith) {
    if (colour == Colour::kWith) rgb.create(height, width, CV_8UC3);
    depth_m.create(height, width, CV_32FC1);
    normals_C.create(height, width, CV_32FC3);
    semantic.create(height, width, CV_8UC1);
    instance.create(height, width, CV_32SC1);
  }
};

}  // namespace autoland
