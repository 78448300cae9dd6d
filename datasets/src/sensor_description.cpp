#include <autoland/datasets/sensor_description.hpp>

namespace autoland::datasets {

io::SensorDescription stereoSensorDescription(const std::string& method, const sensor::StereoRig& rig,
                                              const PinholeCamera& camera, const sensor::SgbmSettings& sgbm,
                                              const sensor::StereoModel& model, double nearest_m) {
  io::SensorDescription d;
  d.stereo = method;
  if (!d.hasStereo()) return d;
  d.rig = io::RigDescription{rig.baseline_m, rig.fb(camera)};
  d.nearest_m = nearest_m;
  io::SgbmDescription& s = d.sgbm;
  s.num_disparities = sgbm.num_disparities;
  s.block_size = sgbm.block_size;
  s.p1 = sgbm.p1();
  s.p2 = sgbm.p2();
  s.uniqueness_ratio = sgbm.uniqueness_ratio;
  s.speckle_window_px = sgbm.speckle_window_px;
  s.speckle_range_px = sgbm.speckle_range_px;
  s.disp12_max_diff_px = sgbm.disp12_max_diff_px;
  s.image_noise_dn = sgbm.image_noise_dn;
  s.wls = sgbm.wls;
  s.wls_min_confidence = sgbm.wls_min_confidence;
  io::StereoModelDescription& m = d.model;
  m.sigma_d_px = model.sigma_d_px;
  m.quantum_px = model.quantum_px;
  m.texture_dn = model.texture_dn;
  m.measured_share = model.measured_share;
  m.wrong_share = model.wrong_share;
  m.sigma_d_by_texture = model.sigma_d_by_texture;
  m.pixel_locking = model.pixel_locking;
  m.sigma_wrong_px = model.sigma_wrong_px;
  m.blob_px = model.blob_px;
  m.block_size = model.block_size;
  m.edge_px = model.edge_px;
  m.edge_step_px = model.edge_step_px;
  return d;
}

}  // namespace autoland::datasets
