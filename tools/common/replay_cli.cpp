#include "tools/common/replay_cli.hpp"

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>

#include "rt/app.hpp"
#include "rt/replay.hpp"
#include "tools/common/command.hpp"

namespace imitfilm::cli {

namespace {
void hex64(std::uint64_t v, char out[17]) { std::snprintf(out, 17, "%016" PRIx64, v); }
}  // namespace

int run_replay_command(const char* tool_and_command, int argc, char** argv, const ReplayOption* extras, std::size_t n_extras) {
  Args args;
  if (n_extras > kMaxReplayOptions || (n_extras > 0 && extras == nullptr)) {
    return fail(kExitUsage, tool_and_command, "internal: %zu extra replay options, at most %zu", n_extras, kMaxReplayOptions);
  }
  OptionSpec specs[kMaxReplayOptions];
  for (std::size_t i = 0; i < n_extras; ++i) specs[i] = extras[i].spec;
  const std::size_t n_specs = n_extras;
  if (!args.parse(argc, argv, 1, specs, n_specs)) return fail(kExitUsage, tool_and_command, "%s", args.error());
  if (args.help()) {
    print_help(tool_and_command, n_extras > 0 ? "LOG [options] [--json]" : "LOG [--json]",
               "Replays a flight log on virtual time: feeds its inputs and schedule back through the task set it\n"
               "names, compares every output with the logged one, and prints the output digest and deadline\n"
               "misses. Exit status 0 when every output matches, 1 when any differs.",
               specs, n_specs);
    return kExitOk;
  }
  if (args.positional_count() != 1) {
    return fail(kExitUsage, tool_and_command, "expected one flight log file (see --help)");
  }
  const char* path = args.positional(0);
  rt::MappedFile file;
  if (!file.open(path)) {
    return fail(kExitIo, tool_and_command, "cannot read '%s': %s", path, std::strerror(file.error_number()));
  }
  rt::ReplayReport report;
  rt::Replayer replayer;
  const rt::LogOpenStatus open = replayer.open(file.data(), file.size(), report);
  if (open != rt::LogOpenStatus::kOk) {
    char why[256];
    return fail(kExitUsage, tool_and_command, "'%s': %s", path, rt::describe(open, report.info, why, sizeof why));
  }
  if (report.scan.unknown_type_records > 0) {
    return fail(kExitUsage, tool_and_command,
                "'%s' holds %" PRIu64 " records of unknown type (first: type %u at byte %zu); it was written by a "
                "different build: replay it with that build",
                path, report.scan.unknown_type_records, report.scan.first_unknown_type,
                report.scan.first_unknown_offset);
  }
  if (!report.config.present) {
    return fail(kExitUsage, tool_and_command,
                "'%s' has no intact config record, so the task set that wrote it is unknown; nothing to replay", path);
  }
  rt::App* app = rt::AppRegistry::instance().create(report.info.app_name);
  if (app == nullptr) {
    return fail(kExitUsage, tool_and_command, "'%s' was written by app '%s', which this binary does not contain", path,
                report.info.app_name);
  }
  char err[256] = {};
  for (std::size_t i = 0; i < n_extras; ++i) {
    if (!extras[i].before(args.value(extras[i].spec.name), report.info.app_name, err, sizeof err)) {
      char ignored[256] = {};  // what undoing says is not the reason
      for (std::size_t k = 0; k < i; ++k) extras[k].after(false, ignored, sizeof ignored);  // undo what was set
      return fail(kExitUsage, tool_and_command, "'%s': %s", path, err);
    }
  }
  const bool configured =
      app->configure_for_replay(report.config.app_config, report.config.app_config_size, err, sizeof err);
  for (std::size_t i = 0; i < n_extras; ++i) extras[i].after(configured, err, sizeof err);
  if (!configured) return fail(kExitUsage, tool_and_command, "'%s': %s", path, err);
  if (!replayer.run(*app, report)) return fail(kExitUsage, tool_and_command, "%s", report.error);

  char digest[17], logged[17];
  hex64(report.digest, digest);
  hex64(report.logged_digest, logged);
  if (args.json()) {
    JsonWriter w(stdout, true);
    w.begin_object();
    w.field("log", path);
    w.field("app", report.info.app_name);
    w.field("board", report.config.board);
    w.field("seed", report.config.seed);
    w.field("records", report.scan.records);
    w.field("ticks", report.ticks);
    w.field("inputs", report.inputs_fed);
    w.field("outputs", report.outputs);
    w.field("logged_outputs", report.logged_outputs);
    w.field("mismatches", report.mismatches);
    w.field("missing_outputs", report.missing_outputs);
    w.field("clean_end", report.summary_present);
    w.field("lost_at_end", report.lost_at_end);
    w.key("first_mismatch");
    if (report.first_mismatch[0] != '\0') {
      w.value(report.first_mismatch);
    } else {
      w.null();
    }
    w.field("digest", digest);
    w.field("logged_digest", logged);
    w.field("deadline_misses", report.deadline_misses);
    w.field("budget_overruns", report.budget_overruns);
    w.field("work_bound_exceeded", report.work_bound_exceeded);
    w.key("log_damage").begin_object();
    w.field("corrupt_spans", report.scan.corrupt_spans);
    w.field("skipped_bytes", report.scan.skipped_bytes);
    w.field("truncated_tail_bytes", report.scan.truncated_tail_bytes);
    w.field("records_dropped_by_writer", report.scan.records_dropped_by_writer);
    w.end_object();
    w.end_object();
    w.finish();
  } else {
    std::printf("%s: app %s, board %s, %" PRIu64 " records, %" PRIu64 " ticks\n", path, report.info.app_name,
                report.config.board, report.scan.records, report.ticks);
    std::printf("outputs %" PRIu64 " (log: %" PRIu64 "), mismatches %" PRIu64 ", deadline misses %" PRIu64 "\n",
                report.outputs, report.logged_outputs, report.mismatches, report.deadline_misses);
    std::printf("digest %s (log: %s)\n", digest, logged);
    if (report.first_mismatch[0] != '\0') std::printf("first mismatch: %s\n", report.first_mismatch);
    if (!report.summary_present) {
      std::printf("the log ended uncleanly (no summary record): %" PRIu64 " inputs/outputs past its end not compared\n",
                  report.lost_at_end);
    }
    if (report.scan.corrupt_spans + report.scan.truncated_tail_bytes > 0) {
      std::printf("log damage: %" PRIu64 " corrupt spans (%" PRIu64 " bytes), torn tail %" PRIu64 " bytes\n",
                  report.scan.corrupt_spans, report.scan.skipped_bytes, report.scan.truncated_tail_bytes);
    }
  }
  return report.mismatches == 0 ? kExitOk : kExitFailure;
}

}  // namespace imitfilm::cli
