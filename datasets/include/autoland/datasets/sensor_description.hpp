// The stereo camera's settings as dataset.json describes them (io::SensorDescription): one function, so that a render
// and the mission's saved frames with the same settings describe their sensor identically.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/io/sensor_description.hpp>
#include <autoland/sensor/stereo.hpp>

#include <string>

namespace autoland::datasets {

// method "sgbm" or "model": the rig, the matcher's settings and the error model, and nearest_m, the range the
// matcher's disparities reach; "none": no rig, no stereo.
io::SensorDescription stereoSensorDescription(const std::string& method, const sensor::StereoRig& rig,
                                              const PinholeCamera& camera, const sensor::SgbmSettings& sgbm,
                                              const sensor::StereoModel& model, double nearest_m);

}  // namespace autoland::datasets
