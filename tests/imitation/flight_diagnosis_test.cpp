// IMT-105: why a single-style closed-loop flight (or a mixed demo's segment) failed
// (tools/imitation/flight_diagnosis.hpp), on hand-made verdicts: the reading is named first, then a
// segment never reached, the scene, the tracker, and the flight last.
#include <gtest/gtest.h>

#include <vector>

#include "tools/imitation/flight_diagnosis.hpp"

namespace imitfilm::imitation {
namespace {

constexpr int kFlyBy = 0, kFollow = 2, kOrbiting = 3;

SegmentVerdict verdict(int read, int captured, bool geometric, double hidden = 0.0,
                       std::vector<std::string> failed = {}, double lost = 0.0) {
  SegmentVerdict v;
  v.lost_in_view = lost;
  v.demo_style = read;
  v.captured_style = captured;
  v.geometric_pass = geometric;
  v.hidden_by_scene = hidden;
  v.geometric_failed = std::move(failed);
  return v;
}

TEST(FlightDiagnosis, IMT105_TheReadingThenTheSceneThenTheFlightIsNamed) {
  // Passed: read right, captured right, geometric pass, whatever the scene hid.
  EXPECT_EQ(diagnose_single_style_flight(kFlyBy, {verdict(kFlyBy, kFlyBy, true, 0.3)}).cause, FailureCause::kNone);
  // Read as another style, or cut in two: the demo was misread, even where the scene hid the subject too.
  FlightDiagnosis d = diagnose_single_style_flight(kFlyBy, {verdict(kOrbiting, kOrbiting, false, 0.5, {"lateral_deviation_fraction"})});
  EXPECT_EQ(d.cause, FailureCause::kDemoMisread);
  EXPECT_EQ(d.read_as, "orbiting");
  EXPECT_EQ(d.geometric_failed, "lateral_deviation_fraction");
  d = diagnose_single_style_flight(kOrbiting, {verdict(kFollow, kFollow, true), verdict(kOrbiting, kOrbiting, true)});
  EXPECT_EQ(d.cause, FailureCause::kDemoMisread);
  EXPECT_EQ(d.read_as, "follow + orbiting");
  EXPECT_EQ(d.captured_as, "follow + orbiting");
  // Read right, the subject hidden by a building in a tenth of the frames or more: the scene.
  d = diagnose_single_style_flight(kFlyBy, {verdict(kFlyBy, kOrbiting, false, 0.22, {"framed_fraction"})});
  EXPECT_EQ(d.cause, FailureCause::kSceneHidSubject);
  EXPECT_DOUBLE_EQ(d.hidden_by_scene, 0.22);
  EXPECT_EQ(d.captured_as, "orbiting");
  // Read right, hidden less than that: the flight, unless the tracker lost the subject while it was
  // in view in a tenth of the frames or more (the scene first where both happened).
  d = diagnose_single_style_flight(kFlyBy, {verdict(kFlyBy, kOrbiting, true, 0.05)});
  EXPECT_EQ(d.cause, FailureCause::kFlight);
  EXPECT_EQ(d.geometric_failed, "");
  d = diagnose_single_style_flight(kFlyBy, {verdict(kFlyBy, kOrbiting, true, 0.05, {}, 0.3)});
  EXPECT_EQ(d.cause, FailureCause::kTrackerLostSubject);
  EXPECT_DOUBLE_EQ(d.lost_in_view, 0.3);
  EXPECT_EQ(diagnose_single_style_flight(kFlyBy, {verdict(kFlyBy, kOrbiting, true, 0.2, {}, 0.3)}).cause,
            FailureCause::kSceneHidSubject);
  EXPECT_EQ(diagnose_single_style_flight(kFlyBy, {verdict(kFlyBy, kOrbiting, true, 0.0, {}, 0.09)}).cause, FailureCause::kFlight);
  // A geometric failure alone is the flight's too; a segment never reached (captured as "none",
  // judged by nothing) is named so.
  d = diagnose_single_style_flight(kFlyBy, {verdict(kFlyBy, kFlyBy, false, 0.0, {"framed_fraction", "yaw_sweep_rad"})});
  EXPECT_EQ(d.cause, FailureCause::kFlight);
  EXPECT_EQ(d.geometric_failed, "framed_fraction, yaw_sweep_rad");
  d = diagnose_single_style_flight(kFlyBy, {verdict(kFlyBy, -1, false)});
  EXPECT_EQ(d.cause, FailureCause::kNotReached);
  EXPECT_EQ(d.captured_as, "none");
  EXPECT_EQ(d.geometric_failed, "not judged");
  // No segments at all: nothing was flown, so not a pass, and not the reading's fault.
  EXPECT_EQ(diagnose_single_style_flight(kFlyBy, {}).cause, FailureCause::kNotReached);
  // Measures failed in several segments are listed once each, whatever their names share.
  d = diagnose_single_style_flight(kOrbiting, {verdict(kOrbiting, kOrbiting, false, 0, {"relative_bearing_sweep_rad"}),
                                               verdict(kOrbiting, kOrbiting, false, 0, {"bearing_sweep_rad", "relative_bearing_sweep_rad"})});
  EXPECT_EQ(d.geometric_failed, "relative_bearing_sweep_rad, bearing_sweep_rad");
  // A mixed demo's true segment: by the flown segment imitating its middle, or not reached.
  const SegmentVerdict misnamed = verdict(kOrbiting, kOrbiting, true), flown_right = verdict(kFollow, kFollow, true);
  EXPECT_EQ(diagnose_mixed_segment(kFlyBy, &misnamed).cause, FailureCause::kDemoMisread);
  EXPECT_EQ(diagnose_mixed_segment(kFollow, &flown_right).cause, FailureCause::kNone);
  EXPECT_EQ(diagnose_mixed_segment(kFollow, nullptr).cause, FailureCause::kNotReached);
  EXPECT_EQ(diagnose_mixed_segment(kFollow, nullptr).read_as, "none");
  for (FailureCause c : {FailureCause::kNone, FailureCause::kDemoMisread, FailureCause::kNotReached, FailureCause::kSceneHidSubject,
                         FailureCause::kTrackerLostSubject, FailureCause::kFlight}) {
    EXPECT_GT(std::string(to_string(c)).size(), 5u);
  }
}

}  // namespace
}  // namespace imitfilm::imitation
