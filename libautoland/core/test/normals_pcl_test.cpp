// The steepness stage's normals against PCL's integral-image AVERAGE_3D_GRADIENT on the same frames:
// ours must not be less accurate than the reference, beyond float rounding (the speed comparison is in
// the benchmark).
#include <autoland/testing/pcl_normals.hpp>
#include <autoland/testing/reference_frames.hpp>

#include <autoland/core/costmaps.hpp>
#include <autoland/core/depth.hpp>

#include <gtest/gtest.h>

namespace autoland {
namespace {

TEST(NormalsVsPcl, NoLargerAngularErrorThanPcl) {
  for (const char* name : {"rubble", "ramps", "tilted"}) {
    const testing::ReferenceFrame f = testing::referenceFrame(name);
    cv::Mat clean, valid, ours, ours_valid;
    sanitizeDepth(f.view.depth_m, DepthRange(), clean, valid);
    surfaceNormalsWorld(clean, valid, f.camera, f.T_W_C.linear(), 5, ours, ours_valid);
    testing::PclNormalEstimator pcl;
    pcl.compute(f.view.depth_m, f.camera);
    cv::Mat ref, ref_valid;
    pcl.toWorld(f.T_W_C.linear(), ref, ref_valid);
    // The same pixels for both: well-defined normals where both methods give one.
    const cv::Mat mask = testing::comparableMask(f) & ours_valid & ref_valid;
    int n_ours = 0, n_ref = 0;
    const double e_ours = testing::meanAngularErrorDeg(f, ours, mask, &n_ours);
    const double e_ref = testing::meanAngularErrorDeg(f, ref, mask, &n_ref);
    RecordProperty(std::string(name) + "_ours_deg", std::to_string(e_ours));
    RecordProperty(std::string(name) + "_pcl_deg", std::to_string(e_ref));
    std::cout << name << ": mean angular error ours " << e_ours << " deg over " << n_ours << " px, PCL " << e_ref
              << " deg over " << n_ref << " px\n";
    EXPECT_GT(n_ours, 100000) << name;
    // On exact depth both are exact to float precision (thousandths of a degree): allow that much.
    EXPECT_LE(e_ours, e_ref + 0.01) << name;
    EXPECT_LT(e_ours, 0.05) << name;
  }
}

}  // namespace
}  // namespace autoland
