// What the subcommands of the autoland program share: the table they register into, one-line errors,
// the progress line, and the parsing of list and pair flags. Each subcommand lives in its own file and
// only parses flags and calls a job or a library (no algorithm lives here).
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace autoland::cli {

// A subcommand as registered: its CLI11 app, its full name ("eval truth") and what runs it once parsed.
struct Command {
  CLI::App* app = nullptr;
  std::string name;
  std::function<int()> run;
};
using Commands = std::vector<Command>;

// One function per source file adds its subcommands (main.cpp holds the table of them).
using AddCommands = void (*)(CLI::App& app, Commands& out);
void addDetect(CLI::App& app, Commands& out);
void addDataset(CLI::App& app, Commands& out);
void addPlan(CLI::App& app, Commands& out);
void addTrain(CLI::App& app, Commands& out);
void addScene(CLI::App& app, Commands& out);
void addRender(CLI::App& app, Commands& out);
void addEval(CLI::App& app, Commands& out);
void addTune(CLI::App& app, Commands& out);
void addMission(CLI::App& app, Commands& out);
void addCampaign(CLI::App& app, Commands& out);
void addRos(CLI::App& app, Commands& out);

// The progress line of a long job, shown only when stderr is a terminal: redrawn in place, and ended
// before anything else goes to stderr, an error included.
__attribute__((format(printf, 1, 2))) void showProgress(const char* format, ...);
void endProgress();

// "autoland COMMAND: error: MESSAGE" on one line of stderr (line breaks in the message become spaces);
// returns 1.
int fail(const std::string& command, const std::string& message);

// "NAME=VALUE" of a repeatable flag; form names the expected shape in the error ("KEY=VALUE").
std::pair<std::string, std::string> splitPair(const std::string& text, const char* flag, const char* form);
// "a,b, c" -> {a, b, c}; empty entries dropped.
std::vector<std::string> splitList(const std::string& text);
inline Eigen::Vector3d vec3(const std::vector<double>& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// --model for a method: the file goes under the key of the file the method's registry entry declares;
// std::invalid_argument when it declares none. Returns false (and sets nothing) then if `quiet`.
bool setModelFile(const std::string& method, const std::string& path, std::map<std::string, std::string>& files, bool quiet = false);

// The help text of every registered detector: description, presets, files and parameters.
std::string detectorHelp();

}  // namespace autoland::cli
