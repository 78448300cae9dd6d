#include <autoland/core/pose.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/hash.hpp>
#include <autoland/io/params_file.hpp>
#include <autoland/io/pictures.hpp>
#include <autoland/io/sites_json.hpp>
#include <autoland/testing/scratch.hpp>
#include <autoland/base/files.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace autoland::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return testing::scratchDir("io_test", name); }

TEST(FrameId, FollowsTheConventions) {
  EXPECT_EQ(makeFrameId(12, 15, 25, 90), "p00012_h15_t25_y090");
  EXPECT_EQ(makeFrameId(0, 10, 0, 0), "p00000_h10_t00_y000");
}

// The image headers are read from the formats' specifications before a decoder sees the file: against a file
// OpenCV's EXR writer wrote, and against headers edited by hand.
TEST(ImageHeaders, SizesAreReadAndClaimsPastTheHeaderRefusedBeforeTheDecoder) {
  const fs::path dir = scratch("headers");
  fs::create_directories(dir);
  cv::imwrite((dir / "a.exr").string(), cv::Mat(48, 64, CV_32FC1, cv::Scalar(3.0f)));
  cv::imwrite((dir / "a.png").string(), cv::Mat(48, 64, CV_16UC1, cv::Scalar(3000)));
  const auto bytes = [](const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string exr = bytes(dir / "a.exr");
  EXPECT_EQ(imageHeaderSize(exr, "a.exr"), cv::Size(64, 48));
  EXPECT_EQ(imageHeaderSize(bytes(dir / "a.png"), "a.png"), cv::Size(64, 48));
  EXPECT_NO_THROW(checkImageHeader(dir / "a.exr", 64, 48, "depth"));
  EXPECT_THROW(checkImageHeader(dir / "a.exr", 640, 480, "depth"), IoError);
  // By hand: magic, version 2, a dataWindow, then an attribute claiming 2^31 - 1 bytes, then the header's end.
  const auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };  // little-endian host
  const std::string head = std::string("\x76\x2f\x31\x01", 4) + u32(2);
  const std::string window = std::string("dataWindow\0box2i\0", 17) + u32(16) + u32(0) + u32(0) + u32(63) + u32(47);
  EXPECT_EQ(imageHeaderSize(head + window + std::string(1, '\0'), "hand.exr"), cv::Size(64, 48));
  const std::string huge = std::string("junk\0opaque\0", 12) + u32(0x7fffffff) + "abcd";
  for (const std::string& bad : {head + window + huge + std::string(1, '\0'), head + huge + window, head + window,
                                 head + window.substr(0, 20), head + std::string(1, '\0')}) {
    EXPECT_THROW(imageHeaderSize(bad, "hand.exr"), IoError) << bad.size();
  }
  try {
    imageHeaderSize(head + window + huge + std::string(1, '\0'), "hand.exr");
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("'junk' of 2147483647 bytes"), std::string::npos) << e.what();
  }
  // A name with a newline in it (found by fuzz_dataset_images) is named on one line.
  try {
    imageHeaderSize(head + std::string("ju\nnk\0opaque\0", 13) + u32(0x7fffffff), "hand.exr");
    ADD_FAILURE() << "refused";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("'ju?nk'"), std::string::npos) << e.what();
  }
}

TEST(Sha256, KnownVector) {
  EXPECT_EQ(sha256Hex("abc", 3), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

void expectIoError(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    FAIL() << "no error; expected one mentioning '" << needle << "'";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Dataset, MalformedManifestsNameTheFileAndTheProblem) {
  const fs::path root = scratch("bad");
  fs::create_directories(root);
  expectIoError([&] { DatasetReader r(root); }, "dataset.json");
  writeFileAtomic(root / "dataset.json", std::string("{not json"));
  expectIoError([&] { DatasetReader r(root); }, "not valid JSON");
  writeFileAtomic(root / "dataset.json", std::string(R"({"format": "autoland-dataset", "version": 1})"));
  expectIoError([&] { DatasetReader r(root); }, "missing key 'intrinsics'");
  writeFileAtomic(root / "dataset.json", std::string(R"({"format": "autoland-dataset", "version": 3})"));
  expectIoError([&] { DatasetReader r(root); }, "version 3");
  // A width or height no int holds, or not whole (a cast of 6.6e107 to int is undefined; fuzz_dataset_manifest).
  for (const char* width : {"6.6e107", "-3e9", "640.5"}) {
    writeFileAtomic(root / "dataset.json",
                    std::string(R"({"format": "autoland-dataset", "version": 1, "scenes": ["s"], "intrinsics": {"width": )") +
                        width + R"(, "height": 480, "fx": 320, "fy": 320, "cx": 320, "cy": 240}})");
    expectIoError([&] { DatasetReader r(root); }, "'width' must be a whole number");
  }
  // depth_noise's k: a number, finite and not negative.
  writeFileAtomic(root / "dataset.json",
                  std::string(R"({"format": "autoland-dataset", "version": 1, "scenes": ["s"], "depth_noise": {"k_per_m": -1},
                  "intrinsics": {"width": 640, "height": 480, "fx": 320, "fy": 320, "cx": 320, "cy": 240}})"));
  expectIoError([&] { DatasetReader r(root); }, "depth_noise k_per_m");
  writeFileAtomic(root / "dataset.json",
                  std::string(R"({"format": "autoland-dataset", "version": 1, "scenes": ["s"],
                  "intrinsics": {"width": 640, "height": 480, "fx": 320, "fy": 320, "cx": 320, "cy": 240}})"));
  DatasetReader r(root);
  fs::create_directories(root / "s");
  expectIoError([&] { r.frames("s"); }, "frames.jsonl");
  writeFileAtomic(root / "s" / "frames.jsonl", std::string("{\"frame_id\": \"a\", \"files\": {}}\n"));
  expectIoError([&] { r.frames("s"); }, "missing key 'T_W_C'");
  writeFileAtomic(root / "s" / "frames.jsonl",
                  std::string("{\"frame_id\": \"a\", \"T_W_C\": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "
                              "\"files\": {\"depth\": {\"path\": \"../../etc/passwd\"}}}\n"));
  expectIoError([&] { r.frames("s"); }, "leaves the scene directory");
  writeFileAtomic(root / "s" / "frames.jsonl",
                  std::string("{\"frame_id\": \"a\", \"T_W_C\": [2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "
                              "\"files\": {\"depth\": {\"path\": \"depth/a.exr\"}}}\n"));
  expectIoError([&] { r.frames("s"); }, "rigid");
  writeFileAtomic(root / "s" / "frames.jsonl",
                  std::string("{\"frame_id\": \"a\", \"T_W_C\": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "
                              "\"files\": {\"depth\": {\"path\": \"depth/a.exr\"}}}\n"));
  const auto frames = r.frames("s");
  ASSERT_EQ(frames.size(), 1u);
  expectIoError([&] { r.loadDepth("s", frames[0]); }, "missing");
  // The same frame_id twice: refused, with both lines named (verify lists them instead).
  const std::string line = "{\"frame_id\": \"a\", \"T_W_C\": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "
                           "\"files\": {\"depth\": {\"path\": \"depth/a.exr\"}}}\n";
  writeFileAtomic(root / "s" / "frames.jsonl", line + line);
  expectIoError([&] { r.frames("s"); }, "frames.jsonl:2: frame_id 'a' is listed twice (first on line 1)");
  EXPECT_EQ(r.frames("s", DatasetReader::Duplicates::kList).size(), 2u);
  // A foreign format is named.
  writeFileAtomic(root / "dataset.json", std::string(R"({"format": "autoland-scene", "version": 1})"));
  expectIoError([&] { DatasetReader r2(root); }, "expected \"autoland-dataset\"");
}

// A run killed mid-write leaves ".NAME.tmp.HOST.PID" beside its target. The next run removes those of dead
// writers and keeps a live writer's (a shard writing into the same directory at this moment).
TEST(Dataset, TemporariesOfDeadWritersAreRemovedAndALiveWritersKept) {
  const fs::path dir = scratch("temporaries");
  fs::create_directories(dir);
  writeFileAtomic(dir / "probe.txt", std::string("x"));  // the name writeFileAtomic uses, learnt from a real write
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // reaped: its pid names no process now
  char host[256] = {};
  ::gethostname(host, sizeof(host) - 1);
  std::string h(host);
  for (char& c : h) if (c == '.' || c == '/') c = '_';
  const auto put = [&](const std::string& name) { std::ofstream(dir / name) << "half"; };
  const std::string dead = ".a.png.tmp." + h + "." + std::to_string(child);
  const std::string alive = ".b.png.tmp." + h + "." + std::to_string(::getpid());
  const std::string old_style_dead = ".c.png.tmp." + std::to_string(child);
  const std::string other_host = ".d.png.tmp.some-other-node." + std::to_string(::getpid());
  const std::string other_host_old = ".e.png.tmp.some-other-node.1";
  for (const auto& n : {dead, alive, old_style_dead, other_host, other_host_old}) put(n);
  fs::last_write_time(dir / other_host_old, fs::file_time_type::clock::now() - std::chrono::hours(2));
  put("not.a.tmp.file");  // no leading dot: not ours, kept
  EXPECT_EQ(removeStaleTemporaries(dir), 3u);
  EXPECT_FALSE(fs::exists(dir / dead));
  EXPECT_FALSE(fs::exists(dir / old_style_dead));
  EXPECT_FALSE(fs::exists(dir / other_host_old));
  EXPECT_TRUE(fs::exists(dir / alive));
  EXPECT_TRUE(fs::exists(dir / other_host));
  EXPECT_TRUE(fs::exists(dir / "not.a.tmp.file"));
  EXPECT_TRUE(fs::exists(dir / "probe.txt"));
  // Through the writer: beginScene on a resume clears what a killed render left in the scene's folders.
  const fs::path root = scratch("temporaries_writer");
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  {
    DatasetWriter w(root, cam, "test", SensorDescription{}, "{}");
    w.beginScene("s", "{}", true);
  }
  std::ofstream(root / "s" / "depth" / dead) << "half";
  ASSERT_TRUE(fs::exists(root / "s" / "depth" / dead));
  DatasetWriter w(root, cam, "test", SensorDescription{}, "{}");
  w.beginScene("s", "{}", true);
  EXPECT_FALSE(fs::exists(root / "s" / "depth" / dead));
}

// Version 1 and version 2 manifests written by hand to docs/conventions.md: the sensor's depth and pose
// are read where a version-2 dataset has them and refused, in one line, where it does not.
TEST(Dataset, VersionOneAndTwoWrittenByHand) {
  const fs::path root = scratch("v12");
  fs::create_directories(root / "s" / "depth");
  fs::create_directories(root / "s" / "depth_stereo");
  const std::string intr = R"("intrinsics": {"width": 4, "height": 3, "fx": 2, "fy": 2, "cx": 2, "cy": 1.5})";
  writeFileAtomic(root / "dataset.json", std::string(R"({"format": "autoland-dataset", "version": 1, "scenes": ["s"], )") + intr + "}");
  const cv::Mat z(3, 4, CV_32FC1, cv::Scalar(10.0f)), zs(3, 4, CV_32FC1, cv::Scalar(10.5f));
  ASSERT_TRUE(cv::imwrite((root / "s" / "depth" / "a.exr").string(), z));
  ASSERT_TRUE(cv::imwrite((root / "s" / "depth_stereo" / "a.exr").string(), zs));
  const std::string v1_line = R"({"frame_id": "a", "T_W_C": [1,0,0,0, 0,1,0,0, 0,0,1,20, 0,0,0,1], "files": {"depth": {"path": "depth/a.exr"}}})";
  writeFileAtomic(root / "s" / "frames.jsonl", v1_line + "\n");
  {
    const DatasetReader r(root);
    EXPECT_EQ(r.info().version, 1);
    EXPECT_FALSE(r.info().sensor.hasStereo());
    EXPECT_EQ(r.info().sensor.baseline_m(), 0.0);
    expectIoError([&] { r.checkSource(FrameSource::parse("stereo", "truth")); }, "no stereo depth (version 1");
    expectIoError([&] { r.checkSource(FrameSource::parse("truth", "estimated")); }, "no pose estimates (version 1");
    EXPECT_FALSE(r.frames("s")[0].has_estimate);
  }
  writeFileAtomic(root / "dataset.json",
                  std::string(R"({"format": "autoland-dataset", "version": 2, "scenes": ["s"], "rig": {"baseline_m": 0.12},
                  "stereo": {"method": "sgbm", "model": {"sigma_d_px": 0.2}}, "pose_estimates": {"gps": true}, )") + intr + "}");
  const std::string v2_line =
      std::string(R"({"frame_id": "a", "T_W_C": [1,0,0,0, 0,1,0,0, 0,0,1,20, 0,0,0,1], "T_W_C_est": [1,0,0,0.5, 0,1,0,-0.25, 0,0,1,21, 0,0,0,1], )") +
      R"("time_s": 3.5, "files": {"depth": {"path": "depth/a.exr"}, "depth_stereo": {"path": "depth_stereo/a.exr"}}})";
  writeFileAtomic(root / "s" / "frames.jsonl", v2_line + "\n");
  const DatasetReader r(root);
  EXPECT_EQ(r.info().version, 2);
  EXPECT_EQ(r.info().sensor.stereo, "sgbm");
  EXPECT_DOUBLE_EQ(r.info().sensor.baseline_m(), 0.12);
  EXPECT_DOUBLE_EQ(r.info().sensor.model.sigma_d_px, 0.2);
  const auto frames = r.frames("s");
  ASSERT_TRUE(frames[0].has_estimate);
  EXPECT_DOUBLE_EQ(frames[0].time_s, 3.5);
  const DetectorFrame f = r.loadFrame("s", frames[0], FrameSource::parse("stereo", "estimated"));
  EXPECT_FLOAT_EQ(f.depth_m.at<float>(1, 2), 10.5f);
  EXPECT_TRUE(f.T_W_C.translation().isApprox(Eigen::Vector3d(0.5, -0.25, 21.0)));
  // A stereo depth file cut short or of the wrong size is named, not decoded.
  const std::string good = readTextFile(root / "s" / "depth_stereo" / "a.exr");
  writeFileAtomic(root / "s" / "depth_stereo" / "a.exr", good.substr(0, good.size() / 2));
  expectIoError([&] { r.loadStereoDepth("s", frames[0]); }, "depth_stereo/a.exr");
  ASSERT_TRUE(cv::imwrite((root / "s" / "depth_stereo" / "a.exr").string(), cv::Mat(2, 4, CV_32FC1, cv::Scalar(1.0f))));
  expectIoError([&] { r.loadStereoDepth("s", frames[0]); }, "4x2, the intrinsics say 4x3");
  writeFileAtomic(root / "s" / "depth_stereo" / "a.exr", good);
  const DetectorFrame t = r.loadFrame("s", frames[0]);
  EXPECT_FLOAT_EQ(t.depth_m.at<float>(1, 2), 10.0f);
  EXPECT_TRUE(t.T_W_C.translation().isApprox(Eigen::Vector3d(0.0, 0.0, 20.0)));
  writeFileAtomic(root / "s" / "frames.jsonl",
                  std::string(R"({"frame_id": "a", "T_W_C": [1,0,0,0, 0,1,0,0, 0,0,1,20, 0,0,0,1], "T_W_C_est": [3,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "files": {"depth": {"path": "depth/a.exr"}}})") + "\n");
  expectIoError([&] { r.frames("s"); }, "T_W_C_est is not a rigid transform");
  EXPECT_THROW(FrameSource::parse("lidar", "truth"), std::invalid_argument);
}

// A sensor description without the noise of its stereo depth: one line naming the key, unless the user gives it.
TEST(Dataset, StereoDepthWithoutItsNoiseNeedsSigmaD) {
  const fs::path root = scratch("no_sigma_d");
  fs::create_directories(root / "s");
  writeFileAtomic(root / "dataset.json",
                  std::string(R"({"format": "autoland-dataset", "version": 2, "scenes": ["s"], "rig": {"baseline_m": 0.12},
                  "stereo": {"method": "sgbm"}, "intrinsics": {"width": 4, "height": 3, "fx": 2, "fy": 2, "cx": 2, "cy": 1.5}})"));
  const DatasetReader r(root);
  const FrameSource stereo = FrameSource::parse("stereo", "truth");
  expectIoError([&] { r.checkSource(stereo); }, "stereo.model.sigma_d_px is missing");
  expectIoError([&] { r.depthNoise(stereo); }, "--sigma-d");
  FrameSource given = stereo;
  given.sigma_d_px = 0.5;
  r.checkSource(given);
  EXPECT_DOUBLE_EQ(r.depthNoise(given).k_per_m, 0.5 / (2.0 * 0.12));
  r.checkSource(FrameSource{});  // exact depth needs no sigma_d
}

TEST(SitesFile, ReadsWhatTheWriterWroteAndRefusesForeignAndNewerFiles) {
  const fs::path root = scratch("sites_reader");
  fs::create_directories(root);
  // Written by hand to docs/conventions.md ("Landing sites on disk").
  writeFileAtomic(root / "sites.json", std::string(R"({"format": "autoland-sites", "version": 1, "method": "park",
    "scene": "s", "params": {"margin": 0.2}, "min_safe_score": 0.5, "frames": [], "sites": [],
    "clusters": [{"p_W": [1, 2, 3], "score": 0.9, "members": [0, 1]}, {"p_W": [4, 5, 6], "score": 0.4, "members": [2]}],
    "selection": {"planned": "clusters, best first", "low_battery": {"p_W": [1, 2, 3], "score": 0.9, "members": [0, 1]},
                  "lost_link": null}})"));
  const SitesFile f = readSitesFile(root / "sites.json");
  EXPECT_EQ(f.method, "park");
  ASSERT_EQ(f.clusters.size(), 2u);
  EXPECT_EQ(f.clusters[0].members, 2);
  EXPECT_EQ(f.clusters[1].p_W, Eigen::Vector3d(4, 5, 6));
  ASSERT_TRUE(f.min_safe_score.has_value());
  EXPECT_EQ(*f.min_safe_score, 0.5);
  ASSERT_TRUE(f.low_battery.has_value());
  EXPECT_FALSE(f.lost_link.has_value());
  writeFileAtomic(root / "newer.json", std::string(R"({"format": "autoland-sites", "version": 2, "method": "m", "scene": "s", "clusters": []})"));
  expectIoError([&] { readSitesFile(root / "newer.json"); }, "newer than this build reads");
  writeFileAtomic(root / "foreign.json", std::string(R"({"format": "autoland-dataset", "version": 1})"));
  expectIoError([&] { readSitesFile(root / "foreign.json"); }, "expected \"autoland-sites\"");
  writeFileAtomic(root / "bare.json", std::string(R"({"clusters": []})"));
  expectIoError([&] { readSitesFile(root / "bare.json"); }, "no \"format\" key");
  writeFileAtomic(root / "bad_site.json", std::string(R"({"format": "autoland-sites", "version": 1, "method": "m", "scene": "s",
    "clusters": [{"p_W": [1, 2], "score": 0.9}]})"));
  expectIoError([&] { readSitesFile(root / "bad_site.json"); }, "clusters[0]: p_W must be [x, y, z]");
}

TEST(ParamsFile, RoundTripsAndAcceptsHandWrittenFiles) {
  const fs::path root = scratch("params_file");
  fs::create_directories(root);
  writeParamsFile(root / "p.json", "park", {{"sigma_f_m", 0.03}}, R"({"safe_rate": 0.5})");
  const auto j = nlohmann::json::parse(readTextFile(root / "p.json"));
  EXPECT_EQ(j.at("format"), "autoland-params");
  EXPECT_EQ(j.at("safe_rate"), 0.5);
  EXPECT_EQ(readParamsFile(root / "p.json").at("sigma_f_m"), 0.03);
  writeFileAtomic(root / "hand.json", std::string(R"({"params": {"gate": true, "tau_h_m": 0.04}})"));
  const auto hand = readParamsFile(root / "hand.json");
  EXPECT_EQ(hand.at("gate"), 1.0);
  EXPECT_EQ(hand.at("tau_h_m"), 0.04);
  writeFileAtomic(root / "newer.json", std::string(R"({"format": "autoland-params", "version": 9, "params": {}})"));
  expectIoError([&] { readParamsFile(root / "newer.json"); }, "newer");
  writeFileAtomic(root / "text.json", std::string(R"({"params": {"tau_h_m": "small"}})"));
  expectIoError([&] { readParamsFile(root / "text.json"); }, "params.tau_h_m must be a number");
}

}  // namespace
}  // namespace autoland::io
