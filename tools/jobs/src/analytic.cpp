#include <autoland/json/json_file.hpp>
#include <autoland/base/rng.hpp>
#include <autoland/config.hpp>
#include <autoland/core/depth_noise.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/jobs/analytic.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <cmath>
#include <stdexcept>

namespace autoland::jobs {

namespace {
constexpr const char* kRecipeFormat = "autoland-analytic-world";
constexpr int kRecipeVersion = 1;
}  // namespace

int writeAnalyticDataset(const AnalyticDatasetJob& job) {
  const sim::AnalyticWorld world = sim::AnalyticWorld::named(job.world, job.seed);  // throws on a bad name
  const std::vector<sim::ViewSpec> views = sim::namedSequence(job.world);
  job.camera.validate();
  if (!(job.noise_k_per_m >= 0.0) || !(job.noise_k_per_m <= 1.0)) {
    throw std::invalid_argument("the depth noise k = " + std::to_string(job.noise_k_per_m) + " per m (must be 0 to 1)");
  }
  const std::string scene_id = "analytic-" + job.world;
  nlohmann::ordered_json extra;
  extra["seed"] = job.seed;
  extra["renderer"] = {{"backend", "analytic"}, {"primitives", world.primitives().size()}};
  extra["sweep"] = "analytic sequence '" + job.world + "'";
  io::SensorDescription sensor;  // exact depth, or depth with added noise; no stereo pair
  if (job.noise_k_per_m > 0.0) sensor.depth_noise_k_per_m = job.noise_k_per_m;
  io::DatasetWriter writer(job.out, job.camera, std::string("autoland ") + AUTOLAND_VERSION_STRING, sensor, extra.dump());
  nlohmann::ordered_json scene;
  scene["format"] = kRecipeFormat;
  scene["version"] = kRecipeVersion;
  scene["world"] = job.world;
  scene["seed"] = job.seed;
  scene["primitives"] = world.primitives().size();
  writer.beginScene(scene_id, scene.dump(2) + "\n");
  std::uint64_t frame_number = 0;
  for (const sim::ViewSpec& s : views) {
    const io::FrameRecord rec =
        io::viewRecord(s.position, s.x_m, s.y_m, s.height_m, s.tilt_deg, s.pan_deg,
                       cameraPoseFromMount({s.x_m, s.y_m, s.height_m}, degToRad(s.tilt_deg), degToRad(s.pan_deg)));
    FrameImages images = world.render(job.camera, rec.T_W_C);
    images.instance = cv::Mat();  // an analytic world's primitives are no scene objects
    images.rgb = sim::shadeView(images, rec.T_W_C.linear());
    if (job.noise_k_per_m > 0.0) {
      SplitMix64 rng(job.seed * 0x9E3779B97F4A7C15ull + frame_number * 1000003ull + 17);
      addDepthNoise(images.depth_m, DepthNoise{job.noise_k_per_m}, rng);
    }
    writer.writeFrame(rec, images);
    ++frame_number;
  }
  return static_cast<int>(views.size());
}

std::optional<AnalyticRecipe> readAnalyticRecipe(const std::filesystem::path& scene_json) {
  const std::string where = scene_json.string();
  const nlohmann::json j = readJsonFile(scene_json);
  if (!j.is_object() || j.value("format", std::string()) != kRecipeFormat) return std::nullopt;
  checkFormat(j, where, kRecipeFormat, kRecipeVersion);
  AnalyticRecipe r;
  r.world = jsonString(j, "world", where);
  const nlohmann::json& seed = jsonKey(j, "seed", where);
  if (!seed.is_number_unsigned()) throw IoError(where + ": seed must be a whole number >= 0");
  r.seed = seed.get<std::uint64_t>();
  return r;
}

}  // namespace autoland::jobs
