#pragma once
// `replay LOG [--json]`, shared by the host tool (imitfilm replay) and the board binary
// (imitfilm-flight replay) so both print the very same report for the same log.

#include <cstddef>

#include "tools/common/args.hpp"

namespace imitfilm::cli {

// An extra option a tool adds to its `replay` (the host tool's --action-override and --models; the
// board binary adds none): `before` runs with the option's value (nullptr when it was not given) and
// the name of the app the log was written by, just before configure_for_replay, in the order given;
// false refuses the replay with what `err` says (the `after` of the options before it then runs,
// told the configuration failed, so they can undo what they set). `after` runs right after
// configure_for_replay, told whether it succeeded, and may replace `err` with a more precise reason.
struct ReplayOption {
  OptionSpec spec;
  bool (*before)(const char* value, const char* app_name, char* err, std::size_t err_size);
  void (*after)(bool configured, char* err, std::size_t err_size);
};

inline constexpr std::size_t kMaxReplayOptions = 4;

// argv[0] is the command name. Apps the log may name must be registered with rt::AppRegistry first.
// `extras`: n_extras (at most kMaxReplayOptions) options of the tool's own.
int run_replay_command(const char* tool_and_command, int argc, char** argv, const ReplayOption* extras = nullptr,
                       std::size_t n_extras = 0);

}  // namespace imitfilm::cli
