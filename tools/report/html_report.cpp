// write_report(): the four plots as PNG files and one self-contained HTML page (inline CSS, no
// scripts, no external resources) that shows them with the facts, the segments and the files.
#include "tools/report/flight_report.hpp"
#include "tools/report/html_escape.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace imitfilm::report {

namespace fs = std::filesystem;

namespace {

constexpr const char* kCss =
    "body{font-family:sans-serif;margin:24px;color:#141414;background:#fff;max-width:1000px}"
    "table{border-collapse:collapse;margin:8px 0 20px 0}"
    "th,td{border:1px solid #ccc;padding:4px 10px;text-align:left}"
    "th{background:#f2f2f2}"
    "td.num{text-align:right;font-variant-numeric:tabular-nums}"
    ".pass{color:#1a7f1a;font-weight:bold}.fail{color:#c0141e;font-weight:bold}"
    ".missing{color:#888}"
    "figure{margin:12px 0 24px 0}figcaption{color:#555;font-size:90%}"
    "img{max-width:100%;border:1px solid #ddd}";

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

struct Figure {
  const char* file;
  const char* caption;
};
constexpr Figure kFigures[4] = {
    {"probabilities_demo.png", "Style probabilities of the demo video, per snippet; dashed: segment cuts."},
    {"probabilities_flight.png",
     "Style probabilities of the captured footage (the live self-check), per snippet; dashed: flight segment cuts."},
    {"topdown.png", "Top-down paths of drone and subject in world metres (equal axes)."},
    {"actions.png", "Actions: commanded (solid) and measured (dashed): w, v and s."},
};

bool write_plots(const FlightReport& r, const fs::path& dir, std::string& error) {
  const std::string t = r.title.empty() ? "" : r.title + ": ";
  return plot_probabilities(r.demo, r.demo_cuts, t + "demo style probabilities", (dir / kFigures[0].file).string(),
                            error) &&
         plot_probabilities(r.captured, r.flight_cuts, t + "captured style probabilities",
                            (dir / kFigures[1].file).string(), error) &&
         plot_topdown(r.drone, r.subject, r.drone_yaw_rad, t + "top-down paths", (dir / kFigures[2].file).string(),
                      error) &&
         plot_actions(r.actions, t + "actions", (dir / kFigures[3].file).string(), error);
}

std::string page(const FlightReport& r, const fs::path& dir) {
  std::ostringstream h;
  const std::string title = r.title.empty() ? "imitfilm flight report" : r.title;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(title)
    << "</title>\n<style>" << kCss << "</style>\n</head>\n<body>\n";
  h << "<h1>" << html_escape(title) << "</h1>\n";

  h << "<h2>Facts</h2>\n<table class=\"facts\">\n";
  for (const auto& [k, v] : r.facts) {
    h << "<tr><th>" << html_escape(k) << "</th><td>" << html_escape(v) << "</td></tr>\n";
  }
  if (r.facts.empty()) h << "<tr><td>none recorded</td></tr>\n";
  h << "</table>\n";

  int passed = 0;
  for (const SegmentRow& s : r.segments) passed += (s.captured_style == s.demo_style) ? 1 : 0;
  h << "<h2>Segments</h2>\n<p>" << passed << " of " << r.segments.size()
    << " segments captured in the demo's style (pass: the captured style equals the demo style).</p>\n";
  h << "<table class=\"segments\">\n<tr><th>#</th><th>demo style</th><th>start (s)</th><th>duration (s)</th>"
       "<th>captured style</th><th>agreement</th><th>result</th><th>geometric judge</th><th>subject hidden by the scene</th>"
       "<th>in view, lost by the tracker</th></tr>\n";
  for (std::size_t i = 0; i < r.segments.size(); ++i) {
    const SegmentRow& s = r.segments[i];
    const bool pass = s.captured_style == s.demo_style;
    const std::string captured = s.captured_style < 0 ? "none" : style_name(s.captured_style);
    h << "<tr class=\"segment\"><td class=\"num\">" << i + 1 << "</td><td>" << html_escape(style_name(s.demo_style))
      << "</td><td class=\"num\">" << fixed(s.start_s, 2) << "</td><td class=\"num\">" << fixed(s.duration_s, 2)
      << "</td><td>" << html_escape(captured) << "</td><td class=\"num\">" << fixed(s.agreement * 100.0, 0)
      << " %</td><td class=\"" << (pass ? "pass\">&#10004; pass" : "fail\">&#10008; fail") << "</td><td>"
      << html_escape(s.geometric.empty() ? "not judged" : s.geometric) << "</td><td class=\"num\">"
      << fixed(s.hidden_by_scene * 100.0, 0) << " %</td><td class=\"num\">" << fixed(s.lost_in_view * 100.0, 0)
      << " %</td></tr>\n";
  }
  h << "</table>\n";

  h << "<h2>Plots</h2>\n";
  for (const Figure& f : kFigures) {
    h << "<figure><a href=\"" << f.file << "\"><img src=\"" << f.file << "\" alt=\"" << html_escape(f.caption)
      << "\"></a><figcaption>" << html_escape(f.caption) << "</figcaption></figure>\n";
  }

  h << "<h2>Files</h2>\n<ul class=\"files\">\n";
  for (const auto& [name, what] : r.files) {
    std::error_code ec;
    const bool exists = !name.empty() && fs::exists(dir / name, ec);
    if (exists) {
      h << "<li><a href=\"" << html_escape(url_encode_path(name)) << "\">" << html_escape(name) << "</a>: "
        << html_escape(what) << "</li>\n";
    } else {
      h << "<li class=\"missing\">" << html_escape(name) << ": " << html_escape(what) << " (missing)</li>\n";
    }
  }
  h << "</ul>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace

bool write_report(const FlightReport& report, const std::string& dir, std::string& error) {
  if (dir.empty()) {
    error = "write_report: no output folder given";
    return false;
  }
  const fs::path d(dir);
  std::error_code ec;
  fs::create_directories(d, ec);
  if (ec || !fs::is_directory(d, ec)) {
    error = "cannot create the report folder " + dir + (ec ? ": " + ec.message() : "");
    return false;
  }
  if (!write_plots(report, d, error)) return false;

  // Written beside, then renamed: a reader never sees half a page.
  const fs::path final_path = d / "report.html";
  const fs::path tmp_path = d / "report.html.tmp";
  {
    std::ofstream out(tmp_path, std::ios::binary | std::ios::trunc);
    if (!out) {
      error = "cannot write " + tmp_path.string();
      return false;
    }
    out << page(report, d);
    out.flush();
    if (!out) {
      error = "cannot write " + tmp_path.string() + " (disk full?)";
      fs::remove(tmp_path, ec);
      return false;
    }
  }
  fs::rename(tmp_path, final_path, ec);
  if (ec) {
    error = "cannot rename " + tmp_path.string() + " to " + final_path.string() + ": " + ec.message();
    fs::remove(tmp_path, ec);
    return false;
  }
  return true;
}

}  // namespace imitfilm::report
