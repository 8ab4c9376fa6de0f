// write_report(): the HTML page and its PNGs (REP-007, REP-008 in tools/report/README.md).
#include "tests/report/report_test_util.hpp"
#include "tools/report/flight_report.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <sstream>

namespace imitfilm::report {
namespace {


std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int occurrences(const std::string& hay, const std::string& needle) {
  int n = 0;
  for (std::size_t pos = hay.find(needle); pos != std::string::npos; pos = hay.find(needle, pos + 1)) ++n;
  return n;
}

FlightReport sample_report() {
  FlightReport r;
  r.title = "imitfilm demo: orbiting <script>alert(1)</script> & co";
  r.facts = {{"scene seed", "7"}, {"wall time", "41.3 s"}, {"replay mismatches", "0"}, {"note", "a<b"}};
  for (int i = 0; i < 20; ++i) {
    r.demo.t_s.push_back(0.25 * i);
    r.demo.p.push_back({0.1f, 0.1f, 0.1f, 0.6f, 0.1f});
  }
  r.captured = r.demo;
  r.demo_cuts = {{2.5}};
  r.segments = {{3, 0.0, 2.5, 3, 0.92, "pass", 0.0, 0.0}, {0, 2.5, 2.5, 4, 0.25, "fail: framed_fraction", 0.22, 0.05}};
  r.drone = {{0, 1, 2, 3}, {0, 1, 0, -1}};
  r.subject = {{0, 0.5, 1, 1.5}, {0, 0, 0, 0}};
  r.actions.t_s = {0, 0.1, 0.2};
  r.actions.commanded = {{0, 0, 0.1f, 1, 0, 0, 0.3f}, {0, 0, 0.2f, 1, 0, 0, 0.3f}, {0, 0, 0.1f, 1, 0, 0, 0.3f}};
  r.files = {{"flight.log", "the flight log"}, {"captured video.avi", "what the drone filmed"},
             {"never_written.avi", "a file that is not there"}};
  return r;
}

TEST(ReportHtml, WritesThePageWithFactsSegmentsPlotsAndFiles) {  // REP-007
  const test::TempDir tmp_dir;
  const auto& dir = tmp_dir.path;
  { std::ofstream(dir / "flight.log") << "x"; }
  { std::ofstream(dir / "captured video.avi") << "x"; }
  std::string err;
  ASSERT_TRUE(write_report(sample_report(), dir.string(), err)) << err;
  const std::string html = slurp(dir / "report.html");
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_FALSE(std::filesystem::exists(dir / "report.html.tmp"));

  // Escaping: the title's '<' and '&' and the fact's '<' never reach the page raw.
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("orbiting &lt;script&gt;alert(1)&lt;/script&gt; &amp; co"), std::string::npos);
  EXPECT_NE(html.find("a&lt;b"), std::string::npos);

  // Facts.
  EXPECT_NE(html.find("<th>scene seed</th><td>7</td>"), std::string::npos);
  EXPECT_NE(html.find("<th>replay mismatches</th><td>0</td>"), std::string::npos);
  EXPECT_NE(html.find("41.3 s"), std::string::npos);

  // Segments: one row each, with the style names, the numbers and the pass / fail mark.
  EXPECT_EQ(occurrences(html, "<tr class=\"segment\">"), 2);
  EXPECT_NE(html.find("<td>orbiting</td><td class=\"num\">0.00</td><td class=\"num\">2.50</td><td>orbiting</td>"
                      "<td class=\"num\">92 %</td><td class=\"pass\">"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<td>fly-by</td><td class=\"num\">2.50</td><td class=\"num\">2.50</td><td>super-dolly</td>"
                      "<td class=\"num\">25 %</td><td class=\"fail\">"),
            std::string::npos);
  EXPECT_NE(html.find("1 of 2 segments"), std::string::npos);
  // Beside each verdict: the geometric judge and how much of the segment the subject was lost.
  EXPECT_NE(html.find("&#10004; pass</td><td>pass</td><td class=\"num\">0 %</td><td class=\"num\">0 %</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("&#10008; fail</td><td>fail: framed_fraction</td><td class=\"num\">22 %</td><td class=\"num\">5 %</td></tr>"),
            std::string::npos);

  // The four plots: linked, written, decodable.
  for (const char* png : {"probabilities_demo.png", "probabilities_flight.png", "topdown.png", "actions.png"}) {
    EXPECT_NE(html.find(std::string("<img src=\"") + png + "\""), std::string::npos) << png;
    const cv::Mat img = cv::imread((dir / png).string(), cv::IMREAD_COLOR);
    EXPECT_FALSE(img.empty()) << png;
  }

  // Files: links for those that exist (the name percent-encoded in the href), "missing" for the other.
  EXPECT_NE(html.find("<a href=\"flight.log\">flight.log</a>: the flight log"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"captured%20video.avi\">captured video.avi</a>"), std::string::npos);
  EXPECT_EQ(html.find("href=\"never_written.avi\""), std::string::npos);
  EXPECT_NE(html.find("never_written.avi: a file that is not there (missing)"), std::string::npos);
}

TEST(ReportHtml, EmptyReportIsStillAPage) {  // REP-007
  const test::TempDir tmp_dir;
  const auto dir = tmp_dir.path / "new" / "nested";  // created by write_report
  std::string err;
  ASSERT_TRUE(write_report(FlightReport{}, dir.string(), err)) << err;
  const std::string html = slurp(dir / "report.html");
  EXPECT_NE(html.find("0 of 0 segments"), std::string::npos);
  EXPECT_EQ(occurrences(html, "<tr class=\"segment\">"), 0);
  EXPECT_FALSE(cv::imread((dir / "topdown.png").string(), cv::IMREAD_COLOR).empty());
}

TEST(ReportHtml, UnwritableFolderIsAnErrorNamingIt) {  // REP-008
  const test::TempDir tmp_dir;
  const auto& dir = tmp_dir.path;
  { std::ofstream(dir / "a_file") << "x"; }
  const std::string bad = (dir / "a_file" / "report").string();  // under a regular file
  std::string err;
  EXPECT_FALSE(write_report(sample_report(), bad, err));
  EXPECT_NE(err.find(bad), std::string::npos) << err;
  err.clear();
  EXPECT_FALSE(write_report(sample_report(), "", err));
  EXPECT_FALSE(err.empty());
}

}  // namespace
}  // namespace imitfilm::report
