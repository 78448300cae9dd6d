#include <autoland/io/sensor_description.hpp>

#include <tuple>

namespace autoland::io {

bool SgbmDescription::operator==(const SgbmDescription& o) const {
  return std::tie(num_disparities, block_size, p1, p2, uniqueness_ratio, speckle_window_px, speckle_range_px, disp12_max_diff_px,
                  image_noise_dn, wls, wls_min_confidence) ==
         std::tie(o.num_disparities, o.block_size, o.p1, o.p2, o.uniqueness_ratio, o.speckle_window_px, o.speckle_range_px,
                  o.disp12_max_diff_px, o.image_noise_dn, o.wls, o.wls_min_confidence);
}

bool StereoModelDescription::operator==(const StereoModelDescription& o) const {
  return std::tie(sigma_d_px, quantum_px, texture_dn, measured_share, wrong_share, sigma_d_by_texture, pixel_locking,
                  sigma_wrong_px, blob_px, block_size, edge_px, edge_step_px) ==
         std::tie(o.sigma_d_px, o.quantum_px, o.texture_dn, o.measured_share, o.wrong_share, o.sigma_d_by_texture,
                  o.pixel_locking, o.sigma_wrong_px, o.blob_px, o.block_size, o.edge_px, o.edge_step_px);
}

bool SensorDescription::operator==(const SensorDescription& o) const {
  return std::tie(rig, stereo, nearest_m, sgbm, model, disparity_at_max_height_px, depth_noise_k_per_m) ==
         std::tie(o.rig, o.stereo, o.nearest_m, o.sgbm, o.model, o.disparity_at_max_height_px, o.depth_noise_k_per_m);
}

}  // namespace autoland::io
