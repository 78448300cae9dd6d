// Writes the shards of a synthetic evaluation (docs/conventions.md, "Sharded evaluation"), written from
// the format's description rather than by the evaluation's own writer, for measuring `autoland eval
// merge` at scale: its time and peak memory against the number of records.
// Usage: eval_synthetic_shards OUT RECORDS [SHARDS] [SCENES]
//   RECORDS frames of one method (mittal, exact depth and pose), each with 8 candidates, a decision-map
//   histogram and mittal's stage times; the frames spread over SCENES scenes (default 10) of one small
//   ground-truth map, and over the paper's tilts and heights; SHARDS shards (default 4).
#include <autoland/eval/truth.hpp>

#include <nlohmann/json.hpp>

#include <opencv2/core.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace fs = std::filesystem;
using json = nlohmann::json;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: eval_synthetic_shards OUT RECORDS [SHARDS] [SCENES]\n");
    return 2;
  }
  const fs::path out = argv[1];
  const long long records = std::stoll(argv[2]);
  const int shards = argc > 3 ? std::stoi(argv[3]) : 4;
  const int scene_count = argc > 4 ? std::stoi(argv[4]) : 10;
  if (records < 1 || shards < 1 || scene_count < 1) {
    std::fprintf(stderr, "eval_synthetic_shards: RECORDS, SHARDS and SCENES must be positive\n");
    return 2;
  }
  // One 40 m x 40 m map at 5 cm for every scene: flat ground at z = 0, landable but for a border.
  autoland::eval::LandabilityMap map;
  map.x0 = 0.025;
  map.y0 = 0.025;
  map.cell = 0.05;
  map.height = cv::Mat::zeros(800, 800, CV_32FC1);
  map.semantic = cv::Mat(800, 800, CV_8UC1, cv::Scalar(1));
  map.landable = cv::Mat(800, 800, CV_8UC1, cv::Scalar(255));
  map.mission = cv::Mat::zeros(800, 800, CV_8UC1);
  map.border = 11;
  autoland::eval::writeLandability(map, out / "truth-cache" / "synthetic");

  json scenes = json::array();
  for (int s = 0; s < scene_count; ++s) {
    const long long n = records / scene_count + (s < records % scene_count ? 1 : 0);
    scenes.push_back({{"scene", "s" + std::to_string(s)}, {"frames", n}, {"truth_key", "synthetic"}, {"preset", "rubble-field"}});
  }
  const json truth = {{"cell_m", 0.05}, {"uav_radius_m", 0.26}, {"margin_m", 0.05}, {"max_slope_deg", 15.0}, {"roughness_m", 0.05},
                      {"ring_m", 0.3}, {"clearance_m", 0.5}, {"surface_tolerance_m", 0.1}};
  const json evaluation = {{"dataset", "/synthetic"}, {"dataset_sha256", "synthetic"}, {"methods", {"mittal"}},
                           {"configs", {{"mittal", {{"preset", ""}, {"overrides", json::object()}, {"files", json::object()}}}}},
                           {"sources", json::array({json::array({"truth", "truth"})})}, {"truth", truth}, {"max_frames", 0}, {"examples", 0}, {"scenes", scenes}};
  std::vector<std::ofstream> files;
  for (int k = 1; k <= shards; ++k) {
    const fs::path dir = out / "shards" / ("shard-" + std::to_string(k) + "-of-" + std::to_string(shards));
    fs::create_directories(dir);
    const json m = {{"format", "autoland-eval-shard"}, {"version", 1}, {"shard", {{"k", k}, {"n", shards}}}, {"complete", true},
                    {"evaluation", evaluation}, {"bootstrap", {{"resamples", 1000}, {"seed", 1}, {"level", 0.95}}},
                    {"camera", {{"width", 640}, {"height", 480}, {"fx", 320.0}, {"fy", 320.0}, {"cx", 320.0}, {"cy", 240.0}}},
                    {"baseline_m", 0.12}, {"truth_cache", fs::absolute(out / "truth-cache").string()}, {"scenes_dir", ""}};
    std::ofstream(dir / "shard.json") << m.dump(1) << "\n";
    files.emplace_back(dir / "records.jsonl");
  }
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> xy(0.0, 40.0), score(0.0, 1.0), ms(5.0, 30.0);
  std::uniform_int_distribution<int> px(0, 639), py(0, 479), tilt(0, 11), height(0, 4), count(0, 3000);
  const char* stages[] = {"depth_accuracy", "flatness", "steepness", "energy", "final"};
  long long i = 0;
  for (int s = 0; s < scene_count; ++s) {
    const long long n = scenes[s].at("frames").get<long long>();
    for (long long f = 0; f < n; ++f, ++i) {
      char id[32];
      std::snprintf(id, sizeof(id), "%08lld", f);
      const std::string scene = "s" + std::to_string(s);
      json cands = json::array();
      for (int c = 0; c < 8; ++c) cands.push_back({px(rng), py(rng), xy(rng), xy(rng), 0.01 * score(rng), 1.0 - 0.1 * c});
      json pos = json::array(), neg = json::array();
      for (int b = 0; b < 100; ++b) {
        pos.push_back(count(rng));
        neg.push_back(count(rng));
      }
      json st = json::array();
      for (const char* name : stages) st.push_back({name, ms(rng) / 5});
      const json entry = {{"i", i}, {"scene", scene}, {"frame", id}, {"entry", "mittal"}, {"height_m", 10.0 + 5 * height(rng)},
                          {"tilt_deg", 5.0 * tilt(rng)}, {"pan_deg", 0.0}, {"top1", 1.0}, {"top5", 0.8}, {"top10", 0.9},
                          {"top1_debris", 0.0}, {"top1_safe_debris", 0.0}, {"top1_z_error_m", 0.01}, {"top1_distance_m", 20.0 + score(rng)},
                          {"ap", score(rng)}, {"truth_share", score(rng)}, {"ms", ms(rng)}, {"candidates", cands}, {"stages", st},
                          {"histogram", {pos, neg}}};
      const json frame = {{"i", i}, {"scene", scene}, {"frame", id}, {"frame_line", true}};
      files[static_cast<std::size_t>(i % shards)] << frame.dump() << "\n" << entry.dump() << "\n";
    }
  }
  std::printf("%lld records in %d shards, %d scenes -> %s\n", records, shards, scene_count, out.string().c_str());
  return 0;
}
