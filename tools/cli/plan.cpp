// autoland plan
#include "cli.hpp"

#include <autoland/jobs/plan.hpp>

#include <iostream>
#include <memory>

namespace autoland::cli {

namespace {

struct PlanOptions {
  jobs::PlanJob job;
  std::vector<double> site, start, v0;
  std::string out, from_sites;
};

int runPlan(PlanOptions& o) {
  if (o.site.size() == 3) o.job.site_W = vec3(o.site);
  if (o.start.size() == 3) o.job.start_W = vec3(o.start);
  if (o.v0.size() == 3) o.job.params.start_velocity = vec3(o.v0);
  o.job.from_sites = o.from_sites;
  o.job.out = o.out;
  const auto s = jobs::runPlanJob(o.job);
  std::cout << "plan: " << s.result.waypoints.size() << " waypoints, " << s.result.trajectory.duration() << " s, " << s.length_m
            << " m, peak " << s.result.trajectory.peak(1) << " m/s, planned in " << s.result.planning_s << " s ("
            << s.result.repairs << " repairs) -> " << o.out << "\n";
  return 0;
}

}  // namespace

void addPlan(CLI::App& app, Commands& out) {
  auto o = std::make_shared<PlanOptions>();
  jobs::PlanJob& pj = o->job;
  CLI::App* plan = app.add_subcommand("plan", "Plan a landing trajectory in an OctoMap of a dataset's depth frames");
  plan->add_option("--dataset", pj.dataset, "Dataset whose frames build the map")->required();
  plan->add_option("--site", o->site, "X,Y,Z of the landing site (world, metres)")->delimiter(',')->expected(3);
  plan->add_option("--from-sites", o->from_sites, "sites.json of autoland detect to choose the site from");
  plan->add_option("--mode", pj.mode, "With --from-sites: planned (best cluster), low-battery, lost-link")
      ->check(CLI::IsMember({"planned", "low-battery", "lost-link"}))
      ->capture_default_str();
  plan->add_option("--start", o->start, "X,Y,Z of the start (default: the last frame's camera)")->delimiter(',')->expected(3);
  plan->add_option("--scene", pj.scene, "Scene of the dataset (default: the first)");
  plan->add_option("--resolution", pj.resolution_m, "OctoMap resolution in metres")->capture_default_str();
  plan->add_option("--clear-radius", pj.clear_radius_m,
                   "Known free within this radius of every frame's camera (the UAV flew there), metres")
      ->capture_default_str();
  plan->add_option("--uav-radius", pj.params.uav_radius_m, "UAV radius for the inflation")->capture_default_str();
  plan->add_option("--v-max", pj.params.v_max_mps, "Velocity limit (m/s)")->capture_default_str();
  plan->add_option("--a-max", pj.params.a_max_mps2, "Acceleration limit (m/s^2)")->capture_default_str();
  plan->add_option("--start-velocity", o->v0, "VX,VY,VZ measured at the start (default: at rest)")->delimiter(',')->expected(3);
  plan->add_flag("!--no-confirm", pj.confirm, "No stop above the site to detect again before the descent");
  plan->add_option("--out", o->out, "Output directory (trajectory.json, waypoints.csv, plan.png)")->required();
  out.push_back({plan, "plan", [o] { return runPlan(*o); }});
}

}  // namespace autoland::cli
