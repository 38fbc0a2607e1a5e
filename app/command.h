#pragma once

#include <functional>

namespace CLI {
class App;
class Option;
}

namespace rgbd::app {

// What a chosen subcommand does once the command line is parsed; returns the
// process exit code. Subcommands throw tracking::DataError (and other
// std::exceptions) for bad input; main() turns them into one message.
using Action = std::function<int()>;

// Each Register* adds one subcommand to `app` and, when it is the one given
// on the command line, stores its work in `action`.
void RegisterSynthCommand(CLI::App& app, Action& action);
void RegisterInfoCommand(CLI::App& app, Action& action);
void RegisterEvalCommand(CLI::App& app, Action& action);
void RegisterTrackCommand(CLI::App& app, Action& action);
void RegisterTuneCommand(CLI::App& app, Action& action);
void RegisterEffortCommand(CLI::App& app, Action& action);
void RegisterConvertCommand(CLI::App& app, Action& action);
void RegisterKeysCommand(CLI::App& app, Action& action);
void RegisterProjectCommand(CLI::App& app, Action& action);
void RegisterAnnotateCommand(CLI::App& app, Action& action, int& argc, char** argv);

// --follow-links, the one flag of every command that reads a dataset
// (tracking::ReadDataset): sequence folders that are symlinks to folders
// outside the dataset folder are read instead of refused
// (tracking::DatasetOptions::follow_links). `with` prefixes the help text,
// e.g. "With --dataset: "; empty when the command always reads a dataset.
CLI::Option* AddFollowLinksFlag(CLI::App* sub, bool* follow_links, const char* with = "");

}  // namespace rgbd::app
