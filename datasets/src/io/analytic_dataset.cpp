#include <autoland/config.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/io/analytic_dataset.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <nlohmann/json.hpp>

namespace autoland::io {

int writeAnalyticDataset(const AnalyticDatasetJob& job) {
  const sim::AnalyticWorld world = sim::AnalyticWorld::named(job.world, job.seed);  // throws on a bad name
  const std::vector<sim::ViewSpec> views = sim::namedSequence(job.world);
  job.camera.validate();
  const std::string scene_id = "analytic-" + job.world;
  nlohmann::ordered_json extra;
  extra["seed"] = job.seed;
  extra["renderer"] = {{"backend", "analytic"}, {"primitives", world.primitives().size()}};
  extra["sweep"] = "analytic sequence '" + job.world + "'";
  DatasetWriter writer(job.out, job.camera, std::string("autoland ") + AUTOLAND_VERSION_STRING, extra.dump());
  nlohmann::ordered_json scene;
  scene["format"] = "autoland-analytic-world";
  scene["version"] = 1;
  scene["world"] = job.world;
  scene["seed"] = job.seed;
  scene["primitives"] = world.primitives().size();
  writer.beginScene(scene_id, scene.dump(2) + "\n");
  for (const sim::ViewSpec& s : views) {
    const FrameRecord rec =
        viewRecord(s.position, s.x_m, s.y_m, s.height_m, s.tilt_deg, s.pan_deg,
                   cameraPoseFromMount({s.x_m, s.y_m, s.height_m}, degToRad(s.tilt_deg), degToRad(s.pan_deg)));
    const sim::RenderedView view = world.render(job.camera, rec.T_W_C);
    FrameImages images;
    images.depth_m = view.depth_m;
    images.normals_C = view.normals_C;
    images.semantic = view.semantic;
    images.rgb = sim::shadeView(view, rec.T_W_C.linear());
    writer.writeFrame(rec, images);
  }
  return static_cast<int>(views.size());
}

}  // namespace autoland::io
