#include <autoland/core/pose.hpp>
#include <autoland/datasets/render_job.hpp>
#include <autoland/datasets/renderer.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/base/files.hpp>
#include <autoland/scenes/scene.hpp>
#include <autoland/testing/scratch.hpp>
#include "../src/procedural_texture.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <filesystem>
#include <fstream>

namespace autoland::datasets {
namespace {

namespace fs = std::filesystem;
const PinholeCamera kCam = PinholeCamera::defaultCamera();

fs::path scratch(const std::string& name) { return testing::scratchDir("render_test", name); }

scenes::Scene analytic(const std::string& preset) { return scenes::generateScene(scenes::SceneParams::forPreset(preset)); }

TEST(Embree, PlaneAtKnownHeightGivesExactDepthAndNormals) {
  const scenes::Scene s = analytic("test-flat");  // ground z = 0, roof 10 m square, 6 m high at the origin
  const EmbreeRenderer r(s, {}, LightSettings());
  FrameImages f;
  r.render(kCam, cameraPoseFromMount({-12.0, 0.0, 9.0}, 0.0, 0.0), f);  // ground only: 9 m below
  int checked = 0;
  for (int v = 0; v < kCam.height; v += 7) {
    for (int u = 0; u < 200; u += 7) {  // the left part of the image sees only ground
      ASSERT_NEAR(f.depth_m.at<float>(v, u), 9.0f, 1e-3f);
      const cv::Vec3f n = f.normals_C.at<cv::Vec3f>(v, u);
      EXPECT_NEAR(n[2], -1.0f, 1e-5f);  // up in the world is -z for a camera looking down
      EXPECT_EQ(f.semantic.at<unsigned char>(v, u), static_cast<unsigned char>(SemanticClass::kTerrain));
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_NEAR(r.terrainHeight(3.0, 3.0), 0.0, 1e-6);  // the roof is not terrain
  EXPECT_FALSE(r.clearOfGeometry({0.0, 0.0, 6.5}, 2.0));
  EXPECT_TRUE(r.clearOfGeometry({0.0, 0.0, 12.0}, 2.0));
}

TEST(Embree, BoxOfAKnownClassGivesExactClassesAndDepth) {
  const scenes::Scene s = analytic("test-flat");
  const EmbreeRenderer r(s, {}, LightSettings());
  FrameImages f;
  r.render(kCam, cameraPoseFromMount({0.0, 0.0, 16.0}, 0.0, 0.0), f);
  // The roof (x, y in [-5, 5]) is 10 m below: it spans +-320 * 5 / 10 = 160 px around the centre.
  for (int v = 240 - 150; v <= 240 + 150; v += 10) {
    for (int u = 320 - 150; u <= 320 + 150; u += 10) {
      ASSERT_EQ(f.semantic.at<unsigned char>(v, u), static_cast<unsigned char>(SemanticClass::kHouses)) << u << "," << v;
      ASSERT_NEAR(f.depth_m.at<float>(v, u), 10.0f, 1e-3f);
    }
  }
  for (int v : {5, 474}) {
    for (int u : {5, 634}) EXPECT_EQ(f.semantic.at<unsigned char>(v, u), static_cast<unsigned char>(SemanticClass::kTerrain));
  }
}

// The texture's vector path (AVX2 where the CPU has it) gives the scalar path's value bit for bit.
TEST(ProceduralTexture, TheVectorPathIsTheScalarPathBitForBit) {
  // Every material, footprints from a millimetre (every octave) to metres (none), octaves cut by a texel or not,
  // points near the origin and far out (large lattice coordinates, negative ones).
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(-400.0f, 400.0f), log_fp(-7.0f, 1.5f);
  const float cut[] = {std::numeric_limits<float>::infinity(), 0.5f, 0.05f};
  int compared = 0, differing = 0;
  for (int m = 0; m <= static_cast<int>(Material::kRubble); ++m) {
    for (int i = 0; i < 3000; ++i) {
      const Eigen::Vector3f x(coord(rng), coord(rng), 0.05f * coord(rng));
      const float fp = std::exp(log_fp(rng));
      const float max_cell = cut[i % 3];
      const float a = proceduralTexture(static_cast<Material>(m), x, fp, max_cell, TexturePath::kAuto);
      const float b = proceduralTexture(static_cast<Material>(m), x, fp, max_cell, TexturePath::kScalar);
      differing += std::memcmp(&a, &b, sizeof a) != 0;
      ++compared;
    }
  }
  EXPECT_EQ(differing, 0) << "of " << compared << " (vector path on this CPU: " << vectorTextureAvailable() << ")";
  // The factor is not constant: the comparison saw texture.
  EXPECT_NE(proceduralTexture(Material::kSoil, {1.3f, 2.1f, 0.0f}, 0.01f), proceduralTexture(Material::kSoil, {1.9f, 2.4f, 0.0f}, 0.01f));
}

// The mission maps its descent views from renderDepth at the map's rays: each depth is render()'s at the same
// pixel of the full image, to the bit (a tilted view over the ramps: several surfaces, sky at the top).
TEST(Embree, DepthAloneAtASubsampledCameraIsTheFullRendersDepthAtThosePixels) {
  const scenes::Scene s = analytic("test-ramps");
  const EmbreeRenderer r(s, {}, LightSettings());
  const Eigen::Isometry3d T = cameraPoseFromMount({-12.0, 3.0, 9.0}, degToRad(60.0), degToRad(20.0));
  FrameImages f;
  r.render(kCam, T, f);
  for (const int stride : {1, 4, 8}) {
    const PinholeCamera rays = kCam.subsampled(stride);
    cv::Mat depth;
    r.renderDepth(rays, T, depth);
    ASSERT_EQ(depth.cols, (kCam.width + stride - 1) / stride);
    ASSERT_EQ(depth.rows, (kCam.height + stride - 1) / stride);
    int sky = 0, differ = 0;
    for (int j = 0; j < depth.rows; ++j) {
      for (int i = 0; i < depth.cols; ++i) {
        const float z = depth.at<float>(j, i);
        sky += z == 0.0f;
        differ += z != f.depth_m.at<float>(stride * j, stride * i);
      }
    }
    EXPECT_EQ(differ, 0) << "stride " << stride;
    EXPECT_GT(sky, 0) << "the view should hold sky";
    EXPECT_LT(sky, depth.rows * depth.cols / 2) << "the view should hold mostly surfaces";
  }
}

// Shadows looked up in a map along the sun (LightSettings::shadow_map_cell_m) are the traced shadows but within a cell
// of their edges: over a box on the ground (nadir) and over the ramps (tilted, sloped faces), the pixels that differ
// from the traced render are few, while the shadows themselves darken many.
TEST(Embree, ShadowsFromTheSunsMapAreTheTracedShadowsButAtTheirEdges) {
  LightSettings traced, none, mapped;
  none.shadows = false;
  mapped.shadow_map_cell_m = 0.02;
  for (const std::string preset : {"test-flat", "test-ramps"}) {
    const scenes::Scene s = analytic(preset);
    const EmbreeRenderer rt(s, {}, traced), rn(s, {}, none), rm(s, {}, mapped);
    const Eigen::Isometry3d T = preset == "test-flat" ? cameraPoseFromMount({0.0, 0.0, 30.0}, 0.0, 0.0)
                                                      : cameraPoseFromMount({-12.0, 3.0, 9.0}, degToRad(60.0), degToRad(20.0));
    FrameImages ft, fn, fm;
    rt.render(kCam, T, ft);
    rn.render(kCam, T, fn);
    rm.render(kCam, T, fm);
    auto differing = [](const cv::Mat& a, const cv::Mat& b) {
      cv::Mat d, grey;
      cv::absdiff(a, b, d);
      cv::cvtColor(d, grey, cv::COLOR_BGR2GRAY);
      return cv::Mat(grey > 2);
    };
    const cv::Mat shadow = differing(ft.rgb, fn.rgb), off = differing(ft.rgb, fm.rgb);
    // The shadows' edges, two pixels either side.
    cv::Mat wide, narrow;
    const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5));
    cv::dilate(shadow, wide, k);
    cv::erode(shadow, narrow, k);
    // And the surfaces' own edges (a face's point within a cell of its edge may take its neighbour's first hit): where
    // the normal turns by more than 10 degrees to a neighbouring pixel, two pixels either side.
    cv::Mat crease(shadow.size(), CV_8U, cv::Scalar(0));
    for (int v = 1; v < kCam.height; ++v) {
      for (int u = 1; u < kCam.width; ++u) {
        const cv::Vec3f n = ft.normals_C.at<cv::Vec3f>(v, u);
        if (n.dot(ft.normals_C.at<cv::Vec3f>(v - 1, u)) < 0.985f || n.dot(ft.normals_C.at<cv::Vec3f>(v, u - 1)) < 0.985f) {
          crease.at<unsigned char>(v, u) = 255;
        }
      }
    }
    cv::dilate(crease, crease, k);
    const cv::Mat away = off & ~(wide & ~narrow) & ~crease;
    EXPECT_GT(cv::countNonZero(shadow), kCam.width * kCam.height / 200) << preset << ": the view should hold shadows";
    EXPECT_LT(cv::countNonZero(off), cv::countNonZero(shadow) / 20) << preset;
    EXPECT_EQ(cv::countNonZero(away), 0) << preset << ": pixels away from a shadow's edge differ";
    std::printf("%s: %d pixels shadowed, %d differ with the map, %d of them away from an edge\n", preset.c_str(),
                cv::countNonZero(shadow), cv::countNonZero(off), cv::countNonZero(away));
    EXPECT_EQ(cv::countNonZero(ft.depth_m != fm.depth_m), 0) << preset << ": only the shading may differ";
  }
  LightSettings bad;
  bad.shadow_map_cell_m = -0.1;
  EXPECT_THROW(EmbreeRenderer(analytic("test-flat"), {}, bad), std::invalid_argument);
}

TEST(Embree, RampNormalAngleWithinATenthOfADegree) {
  const scenes::SceneParams p = scenes::SceneParams::forPreset("test-ramps");
  const scenes::Scene s = scenes::generateScene(p);
  const EmbreeRenderer r(s, {}, LightSettings());
  const std::size_t n = p.ramp_angles_deg.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double y = (static_cast<double>(i) - 0.5 * (n - 1)) * 9.0;
    const Eigen::Isometry3d T = cameraPoseFromMount({0.0, y, 10.0}, 0.0, 0.0);
    FrameImages f;
    r.render(kCam, T, f);
    const cv::Vec3f nc = f.normals_C.at<cv::Vec3f>(240, 320);
    const Eigen::Vector3d nw = T.linear() * Eigen::Vector3d(nc[0], nc[1], nc[2]);
    EXPECT_NEAR(radToDeg(std::acos(nw.z())), p.ramp_angles_deg[i], 0.1);
    // Planar depth: the point is on the ramp plane z = (x + 4) tan(a).
    const float z = f.depth_m.at<float>(240, 320);
    EXPECT_NEAR(10.0 - z, 4.0 * std::tan(degToRad(p.ramp_angles_deg[i])), 1e-3);
  }
}

// A 40 m square of Terrain textured with a known image of odd size (251 x 199: the mipmaps' halving rounds up).
scenes::Scene texturedPlane(const cv::Mat& image) {
  scenes::TriMesh m;
  for (int i = 0; i < 4; ++i) {
    const double x = (i & 1) ? 20.0 : -20.0, y = (i & 2) ? 20.0 : -20.0;
    m.vertices.emplace_back(x, y, 0.0);
    m.uv.emplace_back((x + 20.0) / 40.0, (y + 20.0) / 40.0);
  }
  m.triangles = {{0, 1, 3}, {0, 3, 2}};
  scenes::Scene s;
  const int t = s.addTexture(image);
  s.add(SemanticClass::kTerrain, "ground", m, false, t);
  return s;
}

// Normalised cross-correlation of two single-channel float images of one size.
double ncc(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat r;
  cv::matchTemplate(a, b, r, cv::TM_CCOEFF_NORMED);
  return r.at<float>(0, 0);
}

TEST(Embree, ATexturedPlaneShowsItsImageInBothViewsAtTheExpectedDisparity) {
  cv::Mat image(199, 251, CV_8UC3);
  cv::RNG rng(7);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 1.2);  // structure over a few texels, the image's own
  const EmbreeRenderer r(texturedPlane(image), {}, LightSettings());
  const double h = 10.0, b = 0.5;  // disparity fx b / h
  const Eigen::Isometry3d T_W_C = cameraPoseFromMount({0.3, -0.2, h}, 0.0, 0.0);
  const Eigen::Isometry3d T_W_R = T_W_C * Eigen::Translation3d(b, 0.0, 0.0);
  FrameImages left, right;
  r.render(kCam, T_W_C, left);
  r.render(kCam, T_W_R, right);
  // Where each left pixel's surface point lies in the texture: its texel (OpenGL's v up, texel centres at halves).
  cv::Mat map_x(kCam.height, kCam.width, CV_32FC1), map_y(kCam.height, kCam.width, CV_32FC1);
  for (int v = 0; v < kCam.height; ++v) {
    for (int u = 0; u < kCam.width; ++u) {
      const float z = left.depth_m.at<float>(v, u);
      ASSERT_NEAR(z, h, 1e-3);
      const Eigen::Vector3d X = T_W_C * Eigen::Vector3d((u - kCam.cx) / kCam.fx * z, (v - kCam.cy) / kCam.fy * z, z);
      map_x.at<float>(v, u) = static_cast<float>((X.x() + 20.0) / 40.0 * image.cols - 0.5);
      map_y.at<float>(v, u) = static_cast<float>((1.0 - (X.y() + 20.0) / 40.0) * image.rows - 0.5);
    }
  }
  const auto grey = [](const cv::Mat& rgb) {
    cv::Mat g;
    cv::cvtColor(rgb, g, cv::COLOR_RGB2GRAY);
    g.convertTo(g, CV_32F);
    return g;
  };
  cv::Mat expected;
  cv::remap(image, expected, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REFLECT101);
  cv::cvtColor(expected, expected, cv::COLOR_BGR2RGB);  // a texture is BGR, a rendered image RGB
  const cv::Mat g_left = grey(left.rgb), g_expected = grey(expected);
  EXPECT_GT(ncc(g_left, g_expected), 0.99);
  // The colour itself: a sunlit horizontal surface shows the image's own values.
  cv::Mat diff;
  cv::absdiff(left.rgb, expected, diff);
  EXPECT_LT(cv::mean(diff)[0] + cv::mean(diff)[1] + cv::mean(diff)[2], 3 * 1.0);  // levels a channel
  // The same image three texels off is not found: the check can fail.
  cv::Mat shifted;
  cv::remap(image, shifted, cv::Mat(map_x + 3.0f), map_y, cv::INTER_LINEAR, cv::BORDER_REFLECT101);
  cv::cvtColor(shifted, shifted, cv::COLOR_BGR2RGB);
  EXPECT_LT(ncc(g_left, grey(shifted)), 0.6);
  // The right view: a block of the left image is found in the same rows, fx b / h to the left.
  const double d = kCam.fx * b / h;
  const cv::Rect block(280, 200, 80, 80);
  cv::Mat scores;
  const cv::Mat g_right = grey(right.rgb);
  cv::matchTemplate(g_right.rowRange(block.y, block.y + block.height), g_left(block), scores, cv::TM_CCOEFF_NORMED);
  double best = 0;
  cv::Point at;
  cv::minMaxLoc(scores, nullptr, &best, nullptr, &at);
  EXPECT_GT(best, 0.97);
  EXPECT_NEAR(block.x - at.x, d, 0.5) << "disparity";
}

TEST(Sweep, PaperAndQuickAndShards) {
  EXPECT_EQ(Sweep::paper().viewsPerPosition(), 480u);
  EXPECT_EQ(Sweep::quick().viewsPerPosition(), 8u);
  EXPECT_THROW(Sweep::byName("slow"), std::invalid_argument);
  for (const char* bad : {"5/4", "0/2", "x", "1/0", "2", "-1/3", "1/2x"}) {
    EXPECT_THROW(ShardSpec::parse(bad), std::invalid_argument) << bad;
  }
  const ShardSpec s = ShardSpec::parse("2/3");
  EXPECT_EQ(s.k, 2);
  EXPECT_EQ(s.n, 3);
  // Disjoint and covering.
  for (std::size_t i = 0; i < 30; ++i) {
    int owners = 0;
    for (int k = 1; k <= 3; ++k) owners += ShardSpec{k, 3}.owns(i);
    EXPECT_EQ(owners, 1);
  }
}

TEST(Sweep, PosesFollowTheMountConvention) {
  scenes::SceneParams p = scenes::SceneParams::forPreset("test-flat");
  const scenes::Scene s = scenes::generateScene(p);
  const EmbreeRenderer r(s, {}, LightSettings());
  const Placement plan = planViews(r, s, Sweep::paper(), 2, 3);
  ASSERT_EQ(plan.views.size() + static_cast<std::size_t>(plan.views_dropped), 960u);
  for (const ViewPlan& v : plan.views) {
    const double t = degToRad(v.tilt_deg), pn = degToRad(v.pan_deg);
    const Eigen::Vector3d axis = v.T_W_C.linear().col(2);
    EXPECT_TRUE(axis.isApprox(Eigen::Vector3d(std::sin(t) * std::cos(pn), std::sin(t) * std::sin(pn), -std::cos(t)), 1e-9));
    const Eigen::Vector3d up = -v.T_W_C.linear().col(1);  // image up
    EXPECT_GT(up.dot(Eigen::Vector3d(std::cos(pn), std::sin(pn), 0.0)), 0.0);
    EXPECT_NEAR(v.T_W_C.translation().z(), v.height_m, 1e-5);  // flat terrain at z = 0 (float rays)
    EXPECT_TRUE(r.clearOfGeometry(v.T_W_C.translation(), 2.0));
    EXPECT_EQ(v.frame_id, io::makeFrameId(v.position, v.height_m, v.tilt_deg, v.pan_deg));
  }
}

fs::path smallScene() {
  static const fs::path dir = [] {
    const fs::path d = scratch("scene");
    scenes::SceneParams p = scenes::SceneParams::forPreset("city-block");
    p.size_m = 40.0;
    scenes::writeScene(scenes::generateScene(p), d);
    return d;
  }();
  return dir;
}

RenderJob smallJob(const fs::path& out) {
  RenderJob j;
  j.scene_dir = smallScene();
  j.out = out;
  j.scene_id = "small";
  j.positions = 1;
  return j;
}

TEST(RenderJob, DeterministicAndVerified) {
  const fs::path a = scratch("det_a"), b = scratch("det_b");
  const RenderSummary sa = runRenderJob(smallJob(a));
  runRenderJob(smallJob(b));
  EXPECT_EQ(sa.rendered, 8u);
  EXPECT_EQ(readTextFile(a / "small" / "frames.jsonl"), readTextFile(b / "small" / "frames.jsonl"));
  EXPECT_EQ(readTextFile(a / "dataset.json"), readTextFile(b / "dataset.json"));
  EXPECT_TRUE(io::verifyDataset(a).empty());
  // Re-running skips every frame and changes nothing.
  const RenderSummary again = runRenderJob(smallJob(a));
  EXPECT_EQ(again.skipped, 8u);
  EXPECT_EQ(again.rendered, 0u);
  EXPECT_EQ(readTextFile(a / "small" / "frames.jsonl"), readTextFile(b / "small" / "frames.jsonl"));
  // The detector's reader takes it.
  const io::DatasetReader reader(a);
  const auto frames = reader.frames("small");
  ASSERT_EQ(frames.size(), 8u);
  EXPECT_EQ(reader.loadDepth("small", frames[0]).type(), CV_32FC1);
  for (const char* m : {"rgb", "depth", "depth_png", "normals", "semantic", "instance"}) EXPECT_TRUE(frames[0].files.count(m)) << m;
}

TEST(RenderJob, ShardsUnionEqualsTheWholeRender) {
  const fs::path whole = scratch("whole"), sharded = scratch("sharded");
  runRenderJob(smallJob(whole));
  for (int k = 1; k <= 3; ++k) {
    RenderJob j = smallJob(sharded);
    j.shard = ShardSpec{k, 3};
    runRenderJob(j);
  }
  EXPECT_FALSE(io::verifyDataset(sharded).empty());  // unmerged shards are reported
  EXPECT_EQ(io::mergeShards(sharded), 8u);
  EXPECT_TRUE(io::verifyDataset(sharded).empty());
  for (const char* f : {"dataset.json", "small/frames.jsonl", "small/poses.txt", "small/scene.json"}) {
    EXPECT_EQ(readTextFile(whole / f), readTextFile(sharded / f)) << f;
  }
}

TEST(RenderJob, ResumeRedoesOnlyIncompleteFrames) {
  const fs::path whole = scratch("resume_whole"), cut = scratch("resume_cut");
  runRenderJob(smallJob(whole));
  runRenderJob(smallJob(cut));
  // Simulate a run killed while appending frame 6: a torn last line, and a stray temporary file.
  const fs::path manifest = cut / "small" / "frames.jsonl";
  std::string text = readTextFile(manifest);
  std::size_t pos = 0;
  for (int i = 0; i < 5; ++i) pos = text.find('\n', pos) + 1;
  writeFileAtomic(manifest, text.substr(0, pos + 40));
  const RenderSummary r = runRenderJob(smallJob(cut));
  EXPECT_EQ(r.skipped, 5u);
  EXPECT_EQ(r.rendered, 3u);
  EXPECT_EQ(readTextFile(manifest), readTextFile(whole / "small" / "frames.jsonl"));
  EXPECT_TRUE(io::verifyDataset(cut).empty());
}

TEST(Verify, CatchesTruncatedCorruptedMissingExtraAndDuplicated) {
  const fs::path d = scratch("verify");
  runRenderJob(smallJob(d));
  const io::DatasetReader reader(d);
  const auto frames = reader.frames("small");
  const fs::path dir = d / "small";
  const fs::path rgb = dir / frames[0].files.at("rgb").path;
  const fs::path depth = dir / frames[1].files.at("depth").path;
  const fs::path sem = dir / frames[2].files.at("semantic").path;
  fs::resize_file(rgb, fs::file_size(rgb) / 2);
  {
    std::fstream f(depth, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x5a');
  }
  fs::remove(sem);
  writeFileAtomic(dir / "rgb" / "p09999_h10_t00_y000.png", std::string("x"));
  const std::string line = readTextFile(dir / "frames.jsonl");
  appendLineDurable(dir / "frames.jsonl", line.substr(0, line.find('\n')));
  const auto problems = io::verifyDataset(d);
  auto has = [&](const std::string& needle) {
    for (const auto& p : problems) {
      if (p.find(needle) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("truncated")) << ::testing::PrintToString(problems);
  EXPECT_TRUE(has("corrupt"));
  EXPECT_TRUE(has("missing"));
  EXPECT_TRUE(has("extra file"));
  EXPECT_TRUE(has("more than once"));
}

TEST(RenderJob, BadInputIsRefused) {
  RenderJob j = smallJob(scratch("bad"));
  j.scene_dir = scratch("no_scene");
  EXPECT_THROW(runRenderJob(j), IoError);
  j = smallJob(scratch("bad2"));
  j.positions = 0;
  EXPECT_THROW(runRenderJob(j), std::invalid_argument);
  j = smallJob(scratch("bad3"));
  j.sweep = "slow";
  EXPECT_THROW(runRenderJob(j), std::invalid_argument);
  const fs::path corrupt = scratch("corrupt_scene");
  fs::create_directories(corrupt);
  writeFileAtomic(corrupt / "scene.json", std::string("{}"));
  writeFileAtomic(corrupt / "scene.ply", std::string("ply\nformat nonsense\n"));
  j = smallJob(scratch("bad4"));
  j.scene_dir = corrupt;
  EXPECT_THROW(runRenderJob(j), IoError);
}

TEST(Egl, AgreesWithEmbree) {
  const scenes::Scene s = scenes::readScenePly(smallScene() / "scene.ply");
  const EmbreeRenderer embree(s, {}, LightSettings());
  std::unique_ptr<EglRenderer> egl;
  try {
    egl = std::make_unique<EglRenderer>(s, LightSettings());
  } catch (const std::exception& e) {
    FAIL() << "no EGL: " << e.what();
  }
  for (const auto& T : {cameraPoseFromMount({0, 0, 15}, 0.0, 0.0), cameraPoseFromMount({3, -4, 12}, degToRad(35), degToRad(45)),
                        cameraPoseFromMount({-5, 5, 25}, degToRad(55), degToRad(270))}) {
    FrameImages a, b;
    embree.render(kCam, T, a);
    egl->render(kCam, T, b);
    int depth_ok = 0, depth_n = 0, class_ok = 0, class_n = 0;
    for (int v = 1; v + 1 < kCam.height; ++v) {
      for (int u = 1; u + 1 < kCam.width; ++u) {
        const float za = a.depth_m.at<float>(v, u), zb = b.depth_m.at<float>(v, u);
        ++depth_n;
        depth_ok += (za == 0.0f && zb == 0.0f) || std::fabs(za - zb) <= 0.01f;
        const unsigned char c = a.semantic.at<unsigned char>(v, u);
        bool edge = false;
        for (int dv = -1; dv <= 1 && !edge; ++dv) {
          for (int du = -1; du <= 1; ++du) edge |= a.semantic.at<unsigned char>(v + dv, u + du) != c;
        }
        if (edge) continue;
        ++class_n;
        class_ok += b.semantic.at<unsigned char>(v, u) == c;
      }
    }
    EXPECT_GE(depth_ok, 0.99 * depth_n);
    EXPECT_GE(class_ok, 0.99 * class_n);
  }
}

}  // namespace
}  // namespace autoland::datasets
