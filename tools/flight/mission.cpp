// imitfilm-flight --board NAME --style FILE [--log DIR] [--box x,y,w,h] [--duration S]
//                 [--dji PATH] [--camera PATH] [--can IFNAME]
//
// The filming mission on a board (tools/flight/README.md): the flight core's FilmApp on the
// real-time executor (one SCHED_FIFO thread per rate group, the board's priorities and CPUs), its
// devices the board's own:
//   tx2-m100  the DJI OSDK link on the board's UART, the camera through V4L2, the DroneCAN
//             rangefinder on SocketCAN (optional: the mission flies without it, and says so);
//   host-sim  the simulated flight controller's pseudo-terminal (`imitfilm sim-fc` serves one in
//             real time) and a raw luma file as the camera; no CAN.
// Every device is opened and checked before the executor starts: a missing one is a clear error
// and never a flight. The flight log goes to DIR/flight.log.

#include "tools/flight/mission.hpp"

#include <csignal>
#include <cstdio>
#include <cstring>

#include "boards/host-sim/board.hpp"
#include "boards/tx2-m100/board.hpp"
#include "film/app/film_app.hpp"
#include "hal/camera/raw_file_camera.hpp"
#include "hal/camera/v4l2_camera.hpp"
#include "hal/can/socketcan_bus.hpp"
#include "hal/serial/serial_link.hpp"
#include "rt/log_writer.hpp"
#include "rt/realtime_executor.hpp"
#include "tools/common/args.hpp"
#include "tools/common/command.hpp"

namespace imitfilm::flight {

namespace {

using cli::fail;

constexpr cli::OptionSpec kOptions[] = {
    {"board", cli::OptionKind::kValue, "tx2-m100 or host-sim"},
    {"style", cli::OptionKind::kValue, "the style file to imitate (imitfilm style --out)"},
    {"log", cli::OptionKind::kValue, "folder for the flight log (default: the current folder)"},
    {"box", cli::OptionKind::kValue, "the subject's first box x,y,w,h (top-left, pixels; default: centre 60x160)"},
    {"duration", cli::OptionKind::kValue, "seconds to run at most (default: the style's length + 10 s)"},
    {"dji", cli::OptionKind::kValue, "serial device of the DJI link (default: the board's)"},
    {"camera", cli::OptionKind::kValue, "camera device (tx2-m100, V4L2) or raw luma file (host-sim)"},
    {"can", cli::OptionKind::kValue, "SocketCAN interface (tx2-m100; default can0; 'none' to skip)"},
};
constexpr std::size_t kNumOptions = sizeof kOptions / sizeof kOptions[0];
constexpr const char* kCmd = "imitfilm-flight";
constexpr const char* kHostSimDji = "/tmp/imitfilm-sim-fc";

// Static storage: the app (~11 MiB), the config (holds the style file), the log rings.
film::app::FilmApp g_app;
film::app::FilmConfig g_config;
std::uint8_t g_ring_storage[5][1u << 20];
rt::LogRing g_rings[5];
rt::RealtimeExecutor* g_executor = nullptr;

void on_signal(int) {
  if (g_executor != nullptr) g_executor->request_stop();
}

bool read_file(const char* path, std::uint8_t* buf, std::size_t cap, std::size_t& n) {
  std::FILE* f = std::fopen(path, "rb");
  if (f == nullptr) return false;
  n = std::fread(buf, 1, cap, f);
  std::fclose(f);
  return true;
}

}  // namespace

int run_mission(int argc, char** argv) {
  cli::Args args;
  if (!args.parse(argc, argv, 1, kOptions, kNumOptions)) return fail(cli::kExitUsage, kCmd, "%s", args.error());
  if (args.help()) {
    cli::print_help(kCmd, "--board tx2-m100|host-sim --style FILE [--log DIR] [--box x,y,w,h] [--duration S]",
                    "Flies the filming mission on a board: the style file's segments in order, on the real-time\n"
                    "executor, through the board's devices. Every device is checked before anything flies.",
                    kOptions, kNumOptions);
    return cli::kExitOk;
  }
  const char* board = args.value("board");
  const char* style_path = args.value("style");
  if (board == nullptr || style_path == nullptr) return fail(cli::kExitUsage, kCmd, "give --board NAME and --style FILE (see --help)");
  const bool tx2 = std::strcmp(board, boards::tx2_m100::kName) == 0;
  const bool host = std::strcmp(board, boards::host_sim::kName) == 0;
  if (!tx2 && !host) return fail(cli::kExitUsage, kCmd, "unknown board '%s': use tx2-m100 or host-sim", board);
  const boards::BoardInfo& info = tx2 ? boards::tx2_m100::info() : boards::host_sim::info();

  // The style file: checked before any device is touched.
  std::size_t n = 0;
  if (!read_file(style_path, g_config.style_file, sizeof g_config.style_file, n)) {
    return fail(cli::kExitIo, kCmd, "cannot read the style file '%s': %s", style_path, std::strerror(errno));
  }
  g_config.style_file_size = n;
  film::StyleFile style;
  const film::StyleFileStatus sst = film::decode_style_file(g_config.style_file, n, style);
  if (sst != film::StyleFileStatus::kOk) {
    return fail(cli::kExitUsage, kCmd, "'%s' is not a usable style file: %s (make it again with `imitfilm style --out`)",
                style_path, film::to_string(sst));
  }
  double total_s = 0.0;
  for (std::size_t i = 0; i < style.n_segments; ++i) total_s += style.segments[i].duration_s;
  double duration_s = total_s + 10.0;
  if (args.has("duration")) {
    double d[1];
    if (cli::parse_double_list(args.value("duration"), d, 1) != 1 || !(d[0] > 0.0 && d[0] <= 3600.0)) {
      return fail(cli::kExitUsage, kCmd, "--duration wants seconds in (0, 3600]");
    }
    duration_s = d[0];
  }
  g_config.intrinsics = film::Intrinsics{info.intrinsics.fx_px, info.intrinsics.fy_px, info.intrinsics.cx_px,
                                         info.intrinsics.cy_px, static_cast<int>(info.intrinsics.width_px),
                                         static_cast<int>(info.intrinsics.height_px)};
  double box[4] = {290, 160, 60, 160};
  if (args.has("box") && cli::parse_double_list(args.value("box"), box, 4) != 4) {
    return fail(cli::kExitUsage, kCmd, "--box wants x,y,w,h in pixels");
  }
  g_config.has_first_box = true;
  g_config.first_box = film::PixelBox{static_cast<float>(box[0] + box[2] / 2), static_cast<float>(box[1] + box[3] / 2),
                                      static_cast<float>(box[2]), static_cast<float>(box[3])};

  // The devices, each checked now.
  static hal::serial::SerialLinkConfig serial_config;
  serial_config.path = args.value_or("dji", tx2 ? info.dji_serial.path : kHostSimDji);
  serial_config.port.baud = info.dji_serial.baud;
  static hal::serial::SerialLink serial(serial_config);
  if (!serial.poll(0)) {
    return fail(cli::kExitIo, kCmd, "the DJI link is not there: %s%s", serial.last_error_text(),
                host ? " (start the simulated flight controller first: imitfilm sim-fc)" : "");
  }
  static hal::camera::V4l2Camera v4l2;
  static hal::camera::RawFileCamera raw;
  hal::camera::Camera* camera = nullptr;
  if (tx2) {
    const char* dev = args.value_or("camera", info.camera.path);
    if (v4l2.open(dev) != hal::camera::CameraStatus::kOk) {
      return fail(cli::kExitIo, kCmd, "the camera is not usable: %s", v4l2.error_message());
    }
    camera = &v4l2;
  } else {
    const char* file = args.value("camera");
    if (file == nullptr) return fail(cli::kExitUsage, kCmd, "host-sim needs --camera FILE (raw 640x480 luma frames, e.g. a demo's .y8)");
    const hal::camera::CameraStatus cs = raw.open(file);
    if (cs != hal::camera::CameraStatus::kOk) {
      return fail(cli::kExitIo, kCmd, "the camera file '%s' is not usable: %s", file, hal::camera::to_string(cs));
    }
    camera = &raw;
  }
  static hal::can::SocketCanBus can_bus;
  hal::can::CanBus* can = nullptr;
  const char* can_if = args.value_or("can", tx2 ? info.can.ifname : "none");
  if (std::strcmp(can_if, "none") != 0) {
    if (can_bus.open(can_if, hal::can::SocketCanConfig{}) == hal::can::CanStatus::kOk) {
      can = &can_bus;
    } else {
      std::fprintf(stderr, "%s: warning: no CAN (%s); flying without the rangefinder\n", kCmd, can_bus.error_message());
    }
  }

  film::app::FilmDevices devices;
  devices.dji = &serial;
  devices.dji_supervisor = &serial;
  devices.camera = camera;
  devices.can = can;
  g_app.set_schedule(*info.schedule);
  const film::app::FilmAppStatus ast = g_app.configure(g_config, devices);
  if (ast != film::app::FilmAppStatus::kOk) {
    return fail(cli::kExitUsage, kCmd, "the mission cannot start: %s", film::app::to_string(ast));
  }

  // The flight log and the real-time executor.
  const std::string dir = args.value_or("log", ".");
  const std::string log_path = dir + "/flight.log";
  static rt::FileSink sink;
  if (!sink.open(log_path.c_str())) {
    return fail(cli::kExitIo, kCmd, "cannot write the flight log '%s': %s", log_path.c_str(), std::strerror(sink.error_number()));
  }
  static rt::FlightLogWriter writer;
  writer.open(sink, g_app.name());
  for (int i = 0; i < 5; ++i) {
    g_rings[i].init(g_ring_storage[i], sizeof g_ring_storage[i]);
    writer.add_ring(g_rings[i]);
  }
  static rt::RealtimeExecutor ex;
  rt::RealtimeOptions ro;
  ro.dispatcher_cpu = info.dispatcher_cpu;
  ro.log_thread_cpu = info.log_thread_cpu;
  if (ex.init(g_app, &writer, nullptr, info.name, 1, ro) != rt::ExecutorStatus::kOk) {
    return fail(cli::kExitFailure, kCmd, "the real-time executor refused the %s schedule", info.name);
  }
  if (!ex.realtime_granted()) std::fprintf(stderr, "%s: warning: %s\n", kCmd, ex.realtime_note());
  g_executor = &ex;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::fprintf(stderr, "%s: flying %zu segment(s), %.0f s at most, on %s; log %s (Ctrl-C ends the shot)\n", kCmd,
               style.n_segments, duration_s, info.name, log_path.c_str());
  const rt::ExecutorStatus rs = ex.run(static_cast<std::uint64_t>(duration_s * 100.0));
  ex.finish();
  sink.close();
  g_executor = nullptr;
  const rt::RtCounters& c = ex.counters();
  std::printf("%s: %s; %llu ticks, %llu deadline misses, safety %s, link %s, %llu setpoints sent\n", kCmd,
              rs == rt::ExecutorStatus::kOk ? "done" : rt::to_string(rs), static_cast<unsigned long long>(c.ticks),
              static_cast<unsigned long long>(c.total_deadline_misses()), film::to_string(g_app.safety_state()),
              film::app::to_string(g_app.link().phase), static_cast<unsigned long long>(g_app.stats().setpoints_sent));
  std::printf("replay it with: imitfilm-flight replay %s\n", log_path.c_str());
  return rs == rt::ExecutorStatus::kOk ? cli::kExitOk : cli::kExitFailure;
}

void register_film_app_for_replay() {
  static bool done = false;
  if (done) return;
  done = true;
  g_app.set_schedule(boards::host_sim::kSchedule);
  rt::AppRegistry::instance().add(film::app::FilmApp::kName, []() -> rt::App* { return &g_app; });
}

}  // namespace imitfilm::flight
