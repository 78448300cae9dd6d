// autoland: one program, one subcommand per job (docs/conventions.md, "Command line"). This file is the
// table of the subcommands this build has; each lives in its own file beside it.
#include "cli.hpp"

#include <autoland/config.hpp>

#include <exception>

namespace {

const autoland::cli::AddCommands kCommands[] = {
    autoland::cli::addDetect,
    autoland::cli::addDataset,
#if AUTOLAND_BUILD_PLAN
    autoland::cli::addPlan,
#endif
#if AUTOLAND_BUILD_BASELINES
    autoland::cli::addTrain,
#endif
#if AUTOLAND_BUILD_SCENES
    autoland::cli::addScene,
    autoland::cli::addRender,
#endif
#if AUTOLAND_BUILD_EVAL
    autoland::cli::addEval,
    autoland::cli::addTune,
#endif
#if AUTOLAND_HAVE_MISSION
    autoland::cli::addMission,
    autoland::cli::addCampaign,
#endif
#if AUTOLAND_HAVE_ROS
    autoland::cli::addRos,  // after addDataset: it adds `dataset import-bag`
#endif
};

// "eval truth" for `autoland eval truth ...`: the chain of parsed subcommands.
std::string parsedPath(const CLI::App& app) {
  std::string path;
  const CLI::App* at = &app;
  while (true) {
    const auto subs = at->get_subcommands();
    if (subs.empty()) break;
    at = subs.front();
    path += (path.empty() ? "" : " ") + at->get_name();
  }
  return path;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"autoland: vision-based landing-site detection for UAVs on collapsed buildings"};
  app.set_version_flag("--version", std::string("autoland ") + AUTOLAND_VERSION_STRING);
  app.require_subcommand(1);
  autoland::cli::Commands commands;
  for (const auto add : kCommands) add(app, commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    autoland::cli::fail(parsedPath(app), std::string(e.what()) + " (see --help)");
    return 2;
  }
  const std::string path = parsedPath(app);
  try {
    for (const auto& c : commands) {
      if (c.name == path) return c.run();
    }
    return autoland::cli::fail(path, "this subcommand needs one of its own subcommands (see --help)");
  } catch (const std::exception& e) {
    return autoland::cli::fail(path, e.what());
  }
}
