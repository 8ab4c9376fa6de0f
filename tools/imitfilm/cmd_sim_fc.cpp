// imitfilm sim-fc [--link PATH] [--duration S] [--seed N]
//
// The simulated M100 flight controller (sim/flight_controller + sim/closed_loop DroneVehicle) on a
// pseudo-terminal, stepped on the real clock at 100 Hz: the far end of the DJI link for the board
// binary on the host-sim board (`imitfilm-flight --board host-sim`). Prints the aircraft's state
// once a second.

#include <time.h>

#include <cstdio>
#include <string>

#include "sim/closed_loop/drone_vehicle.hpp"
#include "sim/flight_controller/sim_fc.hpp"
#include "tools/common/command.hpp"

namespace {

using namespace imitfilm;
using cli::fail;

constexpr cli::OptionSpec kOptions[] = {
    {"link", cli::OptionKind::kValue, "symlink to the pseudo-terminal (default /tmp/imitfilm-sim-fc)"},
    {"duration", cli::OptionKind::kValue, "seconds to run (default 60)"},
    {"seed", cli::OptionKind::kValue, "seed of the wind gusts (default 1)"},
};
constexpr std::size_t kNumOptions = sizeof kOptions / sizeof kOptions[0];

int run(int argc, char** argv) {
  const char* cmd = "imitfilm sim-fc";
  cli::Args args;
  if (!args.parse(argc, argv, 1, kOptions, kNumOptions)) return fail(cli::kExitUsage, cmd, "%s", args.error());
  if (args.help()) {
    cli::print_help(cmd, "[--link PATH] [--duration S] [--seed N]",
                    "Runs the simulated Matrice 100 flight controller on a pseudo-terminal in real time, for the\n"
                    "board binary: imitfilm-flight --board host-sim --style F --camera FRAMES.y8", kOptions, kNumOptions);
    return cli::kExitOk;
  }
  long long seed = 1, duration = 60;
  if (!args.get_int("seed", seed) || !args.get_int("duration", duration) || duration <= 0) {
    return fail(cli::kExitUsage, cmd, "--seed and --duration want numbers (duration > 0)");
  }
  const std::string link = args.value_or("link", "/tmp/imitfilm-sim-fc");
  sim::CameraPose start;
  start.position_m = sim::Vec3(0.0, -8.0, 4.0);
  start.yaw_rad = 1.5707963267948966;  // facing north
  start.pitch_rad = -0.2;
  sim::DroneVehicle vehicle(sim::DroneParams{}, sim::GimbalParams{}, start, static_cast<std::uint64_t>(seed));
  sim::fc::SimFlightController fc(vehicle);
  if (!fc.open(link)) return fail(cli::kExitIo, cmd, "cannot open the pseudo-terminal: %s", fc.error().c_str());
  std::fprintf(stderr, "%s: flight controller on %s (-> %s) for %lld s\n", cmd, link.c_str(), fc.device_path().c_str(), duration);
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  const long long ticks = duration * 100;
  for (long long t = 0; t < ticks; ++t) {
    fc.step(static_cast<std::uint64_t>(t) * 10000u);
    if (t % 100 == 0) {
      const sim::DroneState& d = vehicle.drone();
      std::printf("t=%5.1f s  pos %6.2f %6.2f %5.2f  yaw %6.1f deg  authority %s  setpoints %llu\n", static_cast<double>(t) * 0.01,
                  d.position_m.x(), d.position_m.y(), d.position_m.z(), d.yaw_rad * 57.29578, fc.has_authority() ? "yes" : "no",
                  static_cast<unsigned long long>(fc.stats().setpoints_applied));
      std::fflush(stdout);
    }
    next.tv_nsec += 10'000'000;
    if (next.tv_nsec >= 1'000'000'000) {
      next.tv_nsec -= 1'000'000'000;
      ++next.tv_sec;
    }
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
  }
  fc.disconnect();
  return cli::kExitOk;
}

}  // namespace

IMITFILM_COMMAND("sim-fc", "the simulated M100 flight controller on a pseudo-terminal, in real time (host-sim board)", run);
