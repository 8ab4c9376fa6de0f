#include "tools/imitation/flight_diagnosis.hpp"

#include <algorithm>

#include "film/style/segmenter.hpp"

namespace imitfilm::imitation {

namespace {
std::string style_name(int s) { return s >= 0 ? film::to_string(static_cast<film::Style>(s)) : "none"; }
// Adds `item` to the comma-separated `list` unless it is one of its items already.
void add_once(std::vector<std::string>& seen, std::string& list, const std::string& item) {
  if (std::find(seen.begin(), seen.end(), item) != seen.end()) return;
  seen.push_back(item);
  list += (list.empty() ? "" : ", ") + item;
}
}  // namespace

const char* to_string(FailureCause c) {
  switch (c) {
    case FailureCause::kNone: return "passed";
    case FailureCause::kDemoMisread: return "demo misread";
    case FailureCause::kNotReached: return "not reached (the shot ended first)";
    case FailureCause::kSceneHidSubject: return "subject hidden by the scene";
    case FailureCause::kTrackerLostSubject: return "tracker lost the subject in view";
    case FailureCause::kFlight: return "flight";
  }
  return "unknown";
}

FlightDiagnosis diagnose_single_style_flight(int true_style, const std::vector<SegmentVerdict>& segments) {
  FlightDiagnosis d;
  if (segments.empty()) {  // nothing flown to judge
    d.cause = FailureCause::kNotReached;
    d.read_as = d.captured_as = "none";
    return d;
  }
  std::vector<std::string> failed;
  bool read_right = segments.size() == 1, passed = true, reached = true;
  for (const SegmentVerdict& s : segments) {
    d.read_as += (d.read_as.empty() ? "" : " + ") + style_name(s.demo_style);
    d.captured_as += (d.captured_as.empty() ? "" : " + ") + style_name(s.captured_style);
    for (const std::string& m : s.geometric_failed) add_once(failed, d.geometric_failed, m);
    if (!s.geometric_pass && s.geometric_failed.empty()) add_once(failed, d.geometric_failed, "not judged");
    d.hidden_by_scene = std::max(d.hidden_by_scene, s.hidden_by_scene);
    d.lost_in_view = std::max(d.lost_in_view, s.lost_in_view);
    read_right = read_right && s.demo_style == true_style;
    reached = reached && s.captured_style >= 0;
    passed = passed && s.captured_style == true_style && s.geometric_pass;
  }
  if (passed) {
    d.cause = FailureCause::kNone;
  } else if (!read_right) {
    d.cause = FailureCause::kDemoMisread;
  } else if (!reached) {
    d.cause = FailureCause::kNotReached;
  } else if (d.hidden_by_scene >= kLostSubjectFraction) {
    d.cause = FailureCause::kSceneHidSubject;
  } else if (d.lost_in_view >= kLostSubjectFraction) {
    d.cause = FailureCause::kTrackerLostSubject;
  } else {
    d.cause = FailureCause::kFlight;
  }
  return d;
}

FlightDiagnosis diagnose_mixed_segment(int true_style, const SegmentVerdict* flown) {
  if (flown == nullptr) return diagnose_single_style_flight(true_style, {});
  return diagnose_single_style_flight(true_style, {*flown});
}

}  // namespace imitfilm::imitation
