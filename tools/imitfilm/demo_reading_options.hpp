#pragma once
// The options every command that reads a demo shares (imitfilm style, imitate, closed-loop): which
// models read, fly and judge it (--models DIR, tools/imitation/model_set.hpp) and how a demo is cut
// into segments (--cut-penalty, --least-p, tools/imitation/style_extract.hpp), and where a demo's
// camera motion comes from (--demo-motion). Each command lists the specs in its option table, reads
// --demo-motion with read_demo_motion and calls apply_demo_reading_options once, before the first
// demo is read.

#include <string>

#include "tools/common/args.hpp"
#include "tools/imitation/model_set.hpp"
#include "tools/imitation/style_extract.hpp"

namespace imitfilm::tools {

inline constexpr cli::OptionSpec kModelsOption{"models", cli::OptionKind::kValue, imitation::kModelsOptionHelp};
inline constexpr cli::OptionSpec kCutPenaltyOption{"cut-penalty", cli::OptionKind::kValue, imitation::kCutPenaltyHelp};
inline constexpr cli::OptionSpec kLeastPOption{"least-p", cli::OptionKind::kValue, imitation::kLeastPHelp};

// --demo-motion labels|estimated, read into `motion` (left at its value when the option is absent;
// each command words the option's help for what it reads, so its spec stays in the command's
// table). False, with `error` saying what was wrong, for any other value.
bool read_demo_motion(cli::Args& args, imitation::DemoMotion& motion, std::string& error);

// Applies the three for this process; false, with `error` saying which and why, when one is refused
// (then nothing later in the command reads a demo).
bool apply_demo_reading_options(cli::Args& args, std::string& error);

}  // namespace imitfilm::tools
