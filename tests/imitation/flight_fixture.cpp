#include "tests/imitation/flight_fixture.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "film/style/style_file.hpp"
#include "rt/log_format.hpp"
#include "rt/log_reader.hpp"
#include "sim/dataset/clip.hpp"
#include "sim/dataset/clip_writer.hpp"
#include "tools/imitation/imitation_job.hpp"
#include "tools/imitation/style_extract.hpp"

namespace imitfilm::imitation::testing {

std::string make_temp_dir(const char* tag) {
  std::string pattern = std::string("/tmp/imitfilm-") + tag + "-XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (::mkdtemp(buf.data()) == nullptr) return {};
  return std::string(buf.data());
}

void remove_tree(const std::string& dir) {
  std::error_code ec;
  if (!dir.empty()) std::filesystem::remove_all(dir, ec);
}

std::vector<std::uint8_t> orbiting_style_file(const std::string& dir, double segment_s, double demo_s) {
  return demo_style_file(dir, sim::Style::kOrbiting, 3, demo_s, segment_s);
}

std::vector<std::uint8_t> demo_style_file(const std::string& dir, sim::Style style, std::uint64_t seed, double demo_s,
                                          double segment_s) {
  sim::ClipSpec spec;
  spec.style = style;
  spec.seed = seed;
  spec.duration_s = demo_s;
  sim::Clip clip(spec);
  const std::string video = dir + "/demo.avi";
  sim::ClipWriteOptions options;
  options.luma = sim::LumaFormat::kY8;
  sim::write_clip(clip, video, options);
  const StyleExtraction ex = extract_style_from_labels(sim::clip_files_for(video, sim::LumaFormat::kY8).labels);
  film::StyleFile file = ex.file;
  if (segment_s > 0.0) {
    file.n_segments = 1;
    file.segments[0].duration_s = static_cast<float>(segment_s);
  }
  return style_file_bytes(file);
}

std::string describe(const FlightResult& r) {
  std::ostringstream s;
  s << "flight " << r.flight_s << " s, final " << film::to_string(r.final_state) << ", link "
    << film::app::to_string(r.final_phase) << (r.ok ? "" : ", error: " + r.error);
  if (r.pty_delivery_timeouts > 0) s << ", " << r.pty_delivery_timeouts << " pty delivery timeouts (a starved machine)";
  s << "\n";
  for (const SafetyTransition& t : r.transitions) {
    char line[128];
    std::snprintf(line, sizeof line, "  t=%6.2f %-7s (%s)\n", t.t_s, film::to_string(t.state), film::to_string(t.reason));
    s << line;
  }
  return s.str();
}

const SafetyTransition* find_transition(const FlightResult& r, film::SafetyState state, double from_s) {
  for (const SafetyTransition& t : r.transitions) {
    if (t.state == state && t.t_s >= from_s) return &t;
  }
  return nullptr;
}

double min_subject_distance_m(const FlightResult& r) {
  double best = INFINITY;
  for (const FlightSample& s : r.samples) best = std::min(best, (s.camera.position_m - s.subject_m).norm());
  return best;
}

namespace {
float f32_at(const std::uint8_t* p) {
  const std::uint32_t u = rt::get_u32(p);
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}
}  // namespace

SetpointScan scan_setpoints(const std::string& log_path) {
  SetpointScan scan;
  rt::MappedFile file;
  if (!file.open(log_path.c_str())) {
    scan.error = "cannot open " + log_path + ": " + std::strerror(file.error_number());
    return scan;
  }
  rt::LogReader reader;
  const rt::LogOpenStatus st = reader.open(file.data(), file.size());
  if (st != rt::LogOpenStatus::kOk) {
    scan.error = std::string("not a readable flight log: ") + rt::to_string(st);
    return scan;
  }
  rt::RecordView v;
  // Float rounding of the f32 fields on the wire; the limits themselves are exact doubles.
  constexpr double kSlack = 1e-4;
  while (reader.next(v)) {
    if (v.header.type != static_cast<std::uint16_t>(rt::RecordType::kSetpoint)) continue;
    if (v.header.length < 2 + 17) {
      scan.error = "a setpoint record of " + std::to_string(v.header.length) + " bytes";
      return scan;
    }
    const std::uint8_t* p = v.payload + 2;  // after the u16 channel
    const double x = f32_at(p + 1), y = f32_at(p + 5), z = f32_at(p + 9), yaw = f32_at(p + 13);
    ++scan.setpoints;
    const double h = std::hypot(x, y);
    const bool finite = std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::isfinite(yaw);
    if (finite) {
      scan.max_horizontal_m_s = std::max(scan.max_horizontal_m_s, h);
      scan.max_vertical_m_s = std::max(scan.max_vertical_m_s, std::fabs(z));
      scan.max_yaw_deg_s = std::max(scan.max_yaw_deg_s, std::fabs(yaw));
    }
    if (!finite || h > 8.0 + kSlack || std::fabs(z) > 3.0 + kSlack || std::fabs(yaw) > 90.0 + kSlack) {
      if (scan.out_of_limits == 0) {
        char line[160];
        std::snprintf(line, sizeof line, "t=%.2f s: x=%g y=%g z=%g yaw=%g", static_cast<double>(v.header.time_ns) * 1e-9, x,
                      y, z, yaw);
        scan.first_bad = line;
      }
      ++scan.out_of_limits;
    }
  }
  return scan;
}

}  // namespace imitfilm::imitation::testing
