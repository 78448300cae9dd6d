// autoland campaign, autoland campaign merge
#include "cli.hpp"

#include <autoland/mission/campaign.hpp>

#include <cstdio>
#include <memory>

namespace autoland::cli {

namespace {

struct CampaignOptions {
  std::filesystem::path file, out;
  std::string presets, seeds, strategy, objective, depth, methods, preset, shard;
  double duration_s = 0, altitude_m = 0, city_size_m = 0, detect_hz = 0, descent_view_hz = 0, shadow_map_cell_m = 0;
  int confirm_looks = 0, map_view_scale = 0;
  bool no_confirm = false;
};

void printResult(const mission::CampaignResult& r, const std::filesystem::path& out) {
  for (const mission::CampaignCondition& c : r.conditions) {
    std::printf("campaign %s/%s/%s: %d missions, landed %d, safe touchdowns %d", c.preset.c_str(), c.strategy.c_str(), c.depth.c_str(),
                c.missions, c.landed, c.landed_safe);
    for (const auto& [cause, n] : c.causes) std::printf("; %s %d", cause.c_str(), n);
    std::printf("\n");
  }
  std::printf("campaign: %s\n", (out / "report.html").string().c_str());
}

int runCampaign(CampaignOptions& o, const CLI::App& cmd) {
  mission::CampaignShardJob job;
  if (!o.file.empty()) job.spec = mission::CampaignSpec::fromFile(o.file);
  if (cmd.count("--presets")) job.spec.presets = splitList(o.presets);
  if (cmd.count("--seeds")) job.spec.seeds = mission::CampaignSpec::parseSeeds(o.seeds);
  if (cmd.count("--strategy")) job.spec.strategies = splitList(o.strategy);
  if (cmd.count("--objective")) job.spec.objective = o.objective;
  if (cmd.count("--depth")) job.spec.depth = o.depth;
  if (cmd.count("--duration-s")) job.spec.duration_s = o.duration_s;
  if (cmd.count("--altitude-m")) job.spec.altitude_m = o.altitude_m;
  if (cmd.count("--methods")) job.spec.methods = splitList(o.methods);
  if (cmd.count("--preset")) job.spec.preset = o.preset;
  if (cmd.count("--confirm-looks")) job.spec.confirm_looks = o.confirm_looks;
  if (cmd.count("--city-size-m")) job.spec.city_size_m = o.city_size_m;
  if (cmd.count("--detect-hz")) job.spec.detect_hz = o.detect_hz;
  if (cmd.count("--map-view-scale")) job.spec.map_view_scale = o.map_view_scale;
  if (cmd.count("--descent-view-hz")) job.spec.descent_view_hz = o.descent_view_hz;
  if (cmd.count("--shadow-map-cell-m")) job.spec.shadow_map_cell_m = o.shadow_map_cell_m;
  if (o.no_confirm) job.spec.confirm = false;
  job.spec.validate();
  job.out = o.out;
  if (!o.shard.empty()) job.shard = io::ShardSpec::parse(o.shard);
  job.progress = [](const std::string& line) { std::fprintf(stderr, "campaign: %s\n", line.c_str()); };
  const mission::CampaignShardSummary s = mission::runCampaignShard(job);
  std::printf("campaign %s: %d missions, %d flown now (%d threw), %d recorded before\n", job.shard.tag().c_str(), s.missions, s.run,
              s.failed, s.skipped);
  if (job.shard.whole()) printResult(mission::mergeCampaign(job.out), job.out);
  return 0;
}

}  // namespace

void addCampaign(CLI::App& app, Commands& out) {
  auto o = std::make_shared<CampaignOptions>();
  CLI::App* c = app.add_subcommand("campaign", "Fly a grid of seeded missions in shards and merge them (docs/mission.md, \"Campaigns\")");
  c->require_subcommand(0, 1);
  c->add_option("--file", o->file, "Campaign file (JSON: presets, seeds, strategies, depth, duration_s, altitude_m, methods, ...); flags override it");
  c->add_option("--presets", o->presets, "Scene presets, comma-separated (default rubble-field,city-block,open-area,road-rubble,pancake-street,partial-house)");
  c->add_option("--seeds", o->seeds, "Scene seeds A-B or A,B,C (default 101-150: none the tests use)");
  c->add_option("--strategy", o->strategy, "nbv, lawnmower, frontier, or several comma-separated (default lawnmower)");
  c->add_option("--objective", o->objective, "volume (explore the box) or landing (stop at the first reachable site resolved safe); default volume");
  c->add_option("--depth", o->depth, "truth or stereo (default stereo)");
  c->add_option("--duration-s", o->duration_s, "Exploration budget of each mission (default 60 s)");
  c->add_option("--altitude-m", o->altitude_m, "Survey altitude above the terrain (default 6 m)");
  c->add_option("--methods", o->methods, "Detectors, comma-separated; the first lands (default mittal+map)");
  c->add_option("--preset", o->preset, "Preset of the landing method");
  c->add_option("--detect-hz", o->detect_hz, "Frames per second the detectors see, of the camera's 2 (default 0: every frame)");
  c->add_option("--descent-view-hz", o->descent_view_hz, "Views per second on the landing's flights, into the map only (default 0: every state, at the camera's 2)");
  c->add_option("--shadow-map-cell-m", o->shadow_map_cell_m, "The camera's shadows from a map along the sun with cells of this size (m), not traced (default 0: traced)");
  c->add_option("--map-view-scale", o->map_view_scale, "Stereo: the map-only views at 1/SCALE resolution (1 or 2; default 1)");
  c->add_option("--confirm-looks", o->confirm_looks, "Looks at the confirmation height (default 8)");
  c->add_flag("--no-confirm", o->no_confirm, "Land without descending to confirm");
  c->add_option("--city-size-m", o->city_size_m, "Side of the city-block scenes (default 70 m)");
  c->add_option("--shard", o->shard, "K/N: fly only mission i with i mod N = K - 1 (then merge with campaign merge)");
  c->add_option("--out", o->out, "Campaign directory (shards/, missions/, scenes/; campaign.json, missions.csv, report.html)");
  CLI::App* merge = c->add_subcommand("merge", "Join a campaign's shards into campaign.json, missions.csv and report.html");
  auto dir = std::make_shared<std::filesystem::path>();
  merge->add_option("DIR", *dir, "The campaign directory (--out of its shards)")->required();
  out.push_back({c, "campaign", [o, c] {
                   if (o->out.empty()) throw std::invalid_argument("--out is required (see --help)");
                   return runCampaign(*o, *c);
                 }});
  out.push_back({merge, "campaign merge", [dir] {
                   printResult(mission::mergeCampaign(*dir), *dir);
                   return 0;
                 }});
}

}  // namespace autoland::cli
