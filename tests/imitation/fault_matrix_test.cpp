// The safety fault matrix in closed loop (IMT-001..IMT-011, DESIGN.md section 7): each condition
// injected through the simulator and the DJI link on the pty, on the flight core's FilmApp, and the
// supervisor's state followed from FlightResult::transitions. Every flight also keeps its distance
// from the subject (IMT-012) and sends only setpoints within the limits (IMT-013, read back from the
// flight log). IMT-014: a flight log replays with 0 mismatches and the same digest.

#include <gtest/gtest.h>

#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include "tests/imitation/flight_fixture.hpp"
#include "tools/imitation/imitation_job.hpp"

namespace imitfilm::imitation::testing {
namespace {

using film::SafetyReason;
using film::SafetyState;

// The link flies from t = 0.25 s (activation, rates, authority); every fault comes well after.
constexpr double kFaultAtS = 2.0;

class FaultMatrix : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(make_temp_dir("faults"));
    // A 6 s demo (half the set-up time of 12 s, which counts under ASan: every test is a process),
    // its segment stretched to 30 s so that no flight here reaches the end of the mission.
    style_ = new std::vector<std::uint8_t>(orbiting_style_file(*dir_, 30.0, 6.0));
  }
  static void TearDownTestSuite() {
    remove_tree(*dir_);
    delete dir_;
    delete style_;
  }

  // One short flight with `faults`; checks the invariants every flight must hold.
  FlightResult fly_with(const std::vector<FaultEvent>& faults, double flight_s, const char* name,
                        std::uint32_t inject_task = 0xFFFFFFFFu, std::uint32_t inject_every = 0,
                        std::uint32_t inject_cost_us = 0) {
    FlightSetup s;
    s.style_file = *style_;
    s.scene_seed = 2;
    s.faults = faults;
    s.max_flight_s = flight_s;
    s.keep_frames = false;
    s.log_path = *dir_ + "/" + name + ".log";
    s.inject_task = inject_task;
    s.inject_every = inject_every;
    s.inject_cost_us = inject_cost_us;
    FlightResult r = fly(s);
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(r.samples.empty());
    // The faults must hit a flying aircraft, or the test proves nothing.
    double flying_s = -1.0;
    for (const FlightSample& x : r.samples) {
      if (x.phase == film::app::LinkPhase::kFlying) {
        flying_s = x.t_s;
        break;
      }
    }
    EXPECT_GE(flying_s, 0.0) << "the link never reached kFlying\n" << describe(r);
    if (inject_every == 0) {
      EXPECT_LT(flying_s, kFaultAtS) << describe(r);
    }
    EXPECT_GT(r.fc_setpoints, 0u) << describe(r);
    // IMT-012: never within 2.5 m of the subject's feet (the supervisor keeps 3 m; lag allowed).
    EXPECT_GE(min_subject_distance_m(r), 2.5) << describe(r);
    // IMT-013: every setpoint the runtime sent is finite and within the limits.
    const SetpointScan scan = scan_setpoints(s.log_path);
    EXPECT_TRUE(scan.error.empty()) << scan.error;
    EXPECT_GT(scan.setpoints, 0u);
    EXPECT_EQ(scan.out_of_limits, 0u) << "first: " << scan.first_bad;
    log_path_ = s.log_path;
    flying_s_ = flying_s;
    std::printf("%s: flying from t=%.2f s, %s", name, flying_s, describe(r).c_str());  // the transitions, for the record
    return r;
  }

  static std::string* dir_;
  static std::vector<std::uint8_t>* style_;
  std::string log_path_;
  double flying_s_ = -1.0;
};
std::string* FaultMatrix::dir_ = nullptr;
std::vector<std::uint8_t>* FaultMatrix::style_ = nullptr;

bool has_state(const FlightResult& r, SafetyState s) { return find_transition(r, s) != nullptr; }

// The faults that end the shot: the first kEnded at or after `from_s` has one of `reasons` and comes
// no later than `latest_s`, and the flight finishes ended. Returns it, or nullptr after a failure.
const SafetyTransition* expect_shot_ended(const FlightResult& r, std::initializer_list<SafetyReason> reasons,
                                          double from_s, double latest_s) {
  const SafetyTransition* end = find_transition(r, SafetyState::kEnded, from_s);
  if (end == nullptr) {
    ADD_FAILURE() << "the shot never ended\n" << describe(r);
    return nullptr;
  }
  bool expected_reason = false;
  for (SafetyReason want : reasons) expected_reason = expected_reason || end->reason == want;
  EXPECT_TRUE(expected_reason) << "ended for " << film::to_string(end->reason) << "\n" << describe(r);
  EXPECT_LE(end->t_s, latest_s) << describe(r);
  EXPECT_EQ(r.final_state, SafetyState::kEnded) << describe(r);
  return end;
}

// The control: without faults the shot stays active, so every transition below is the fault's.
TEST_F(FaultMatrix, NoFaultStaysActive) {
  const FlightResult r = fly_with({}, 8.0, "none");
  EXPECT_EQ(r.final_state, SafetyState::kActive) << describe(r);
  EXPECT_FALSE(has_state(r, SafetyState::kEnded)) << describe(r);
  EXPECT_FALSE(has_state(r, SafetyState::kSilent)) << describe(r);
  EXPECT_EQ(r.deadline_misses, 0u);
}

// IMT-001: subject hidden 1.5 s -> hover 1 s after last seen, active again when seen.
TEST_F(FaultMatrix, SubjectHiddenBrieflyHoversThenResumes) {
  const FlightResult r = fly_with({{FaultKind::kSubjectHidden, kFaultAtS, 1.5, 0.0}}, 6.0, "hidden-short");
  const SafetyTransition* hover = find_transition(r, SafetyState::kHover, kFaultAtS);
  ASSERT_NE(hover, nullptr) << describe(r);
  EXPECT_EQ(hover->reason, SafetyReason::kSubjectLost) << describe(r);
  EXPECT_GE(hover->t_s, kFaultAtS + 0.7) << describe(r);
  EXPECT_LE(hover->t_s, kFaultAtS + 1.5) << describe(r);
  const SafetyTransition* back = find_transition(r, SafetyState::kActive, hover->t_s);
  ASSERT_NE(back, nullptr) << describe(r);
  EXPECT_EQ(back->reason, SafetyReason::kSubjectFound) << describe(r);
  EXPECT_GE(back->t_s, kFaultAtS + 1.5) << describe(r);
  EXPECT_LE(back->t_s, kFaultAtS + 3.0) << describe(r);
  EXPECT_EQ(r.final_state, SafetyState::kActive) << describe(r);
  EXPECT_FALSE(has_state(r, SafetyState::kEnded)) << describe(r);
}

// IMT-002: subject hidden 6 s -> hover, then the shot ends after 5 s.
TEST_F(FaultMatrix, SubjectHiddenLongEndsTheShot) {
  const FlightResult r = fly_with({{FaultKind::kSubjectHidden, kFaultAtS, 6.0, 0.0}}, 9.0, "hidden-long");
  const SafetyTransition* hover = find_transition(r, SafetyState::kHover, kFaultAtS);
  ASSERT_NE(hover, nullptr) << describe(r);
  const SafetyTransition* end = expect_shot_ended(r, {SafetyReason::kSubjectLostTooLong}, kFaultAtS, kFaultAtS + 5.7);
  ASSERT_NE(end, nullptr);
  EXPECT_GE(end->t_s, kFaultAtS + 4.7) << describe(r);
  EXPECT_GT(end->t_s, hover->t_s);
}

// IMT-003: telemetry silent 0.5 s -> silent after 200 ms, hold when it returns, until resumed.
TEST_F(FaultMatrix, TelemetrySilenceHoldsUntilResume) {
  const FlightResult r = fly_with({{FaultKind::kTelemetrySilent, kFaultAtS, 0.5, 0.0}}, 5.0, "silent");
  const SafetyTransition* silent = find_transition(r, SafetyState::kSilent, kFaultAtS);
  ASSERT_NE(silent, nullptr) << describe(r);
  EXPECT_EQ(silent->reason, SafetyReason::kTelemetrySilent) << describe(r);
  EXPECT_GE(silent->t_s, kFaultAtS + 0.15) << describe(r);
  EXPECT_LE(silent->t_s, kFaultAtS + 0.5) << describe(r);
  const SafetyTransition* hold = find_transition(r, SafetyState::kHold, silent->t_s);
  ASSERT_NE(hold, nullptr) << describe(r);
  EXPECT_EQ(hold->reason, SafetyReason::kTelemetryBack) << describe(r);
  EXPECT_LE(hold->t_s, kFaultAtS + 1.0) << describe(r);
  EXPECT_EQ(r.final_state, SafetyState::kHold) << "no resume: it must still hold\n" << describe(r);
}

// IMT-004: ... and the operator's resume brings the shot back.
TEST_F(FaultMatrix, TelemetrySilenceThenOperatorResume) {
  const FlightResult r = fly_with({{FaultKind::kTelemetrySilent, kFaultAtS, 0.5, 0.0},
                                   {FaultKind::kOperatorResume, kFaultAtS + 2.0, 0.0, 0.0}},
                                  6.0, "silent-resume");
  const SafetyTransition* hold = find_transition(r, SafetyState::kHold, kFaultAtS);
  ASSERT_NE(hold, nullptr) << describe(r);
  const SafetyTransition* back = find_transition(r, SafetyState::kActive, hold->t_s);
  ASSERT_NE(back, nullptr) << describe(r);
  EXPECT_EQ(back->reason, SafetyReason::kOperatorResume) << describe(r);
  EXPECT_GE(back->t_s, kFaultAtS + 2.0) << describe(r);
  EXPECT_LE(back->t_s, kFaultAtS + 2.5) << describe(r);
  EXPECT_EQ(r.final_state, SafetyState::kActive) << describe(r);
}

// IMT-011: the serial line hangs up for 1 s (pty closed, a new one comes back): the telemetry goes
// silent, the supervisor stops commanding, holds when the reopened link brings telemetry back.
TEST_F(FaultMatrix, DisconnectSilencesThenHolds) {
  const FlightResult r = fly_with({{FaultKind::kDisconnect, kFaultAtS, 1.0, 0.0}}, 6.0, "disconnect");
  const SafetyTransition* silent = find_transition(r, SafetyState::kSilent, kFaultAtS);
  ASSERT_NE(silent, nullptr) << describe(r);
  EXPECT_EQ(silent->reason, SafetyReason::kTelemetrySilent) << describe(r);
  EXPECT_LE(silent->t_s, kFaultAtS + 0.5) << describe(r);
  const SafetyTransition* hold = find_transition(r, SafetyState::kHold, silent->t_s);
  ASSERT_NE(hold, nullptr) << "the link did not come back after the pty reopened\n" << describe(r);
  EXPECT_EQ(hold->reason, SafetyReason::kTelemetryBack) << describe(r);
  EXPECT_GE(hold->t_s, kFaultAtS + 1.0) << describe(r);
  EXPECT_LE(hold->t_s, kFaultAtS + 3.0) << describe(r);
  EXPECT_FALSE(has_state(r, SafetyState::kEnded)) << describe(r);
  EXPECT_EQ(r.final_state, SafetyState::kHold) << describe(r);
}

// IMT-005: the flight controller takes control authority away (push 0x02/0x01).
TEST_F(FaultMatrix, AuthorityTakenEndsTheShot) {
  const FlightResult r = fly_with({{FaultKind::kAuthorityTaken, kFaultAtS, 0.0, 0.0}}, 5.0, "authority");
  expect_shot_ended(r, {SafetyReason::kAuthorityLost}, kFaultAtS, kFaultAtS + 1.0);
}

// IMT-006: the RC mode switch leaves F (the FC takes authority too): whichever the runtime sees first.
TEST_F(FaultMatrix, RcModePEndsTheShot) {
  const FlightResult r = fly_with({{FaultKind::kRcModeP, kFaultAtS, 0.0, 0.0}}, 5.0, "rc-p");
  expect_shot_ended(r, {SafetyReason::kAuthorityLost, SafetyReason::kRcNotInFMode}, kFaultAtS, kFaultAtS + 1.0);
}

// IMT-007: battery at 15 % (limit 20 %).
TEST_F(FaultMatrix, BatteryLowEndsTheShot) {
  const FlightResult r = fly_with({{FaultKind::kBatteryLow, kFaultAtS, 0.0, 0.0}}, 5.0, "battery");
  expect_shot_ended(r, {SafetyReason::kBatteryLow}, kFaultAtS, kFaultAtS + 2.0);
}

// IMT-008: the snippet embedding (task 8) overruns its 250 ms deadline on every job (300 ms each):
// every vision job delivers, but late; two missed deadlines in a row end the shot (DESIGN.md s.7).
TEST_F(FaultMatrix, TwoMissedVisionDeadlinesEndTheShot) {
  const FlightResult r = fly_with({}, 5.0, "vision-overrun", 8, 1, 300000);
  EXPECT_GE(r.deadline_misses, 2u) << describe(r);
  const SafetyTransition* end = expect_shot_ended(r, {SafetyReason::kVisionDeadlinesMissed}, 0.0, 1.5);
  ASSERT_NE(end, nullptr);
  EXPECT_GT(end->t_s, flying_s_) << "the shot must end in flight\n" << describe(r);
}

// IMT-008b: the action network (task 9) takes 600 ms a job: no vision output for two deadlines.
TEST_F(FaultMatrix, VisionStalledTwoPeriodsEndsTheShot) {
  const FlightResult r = fly_with({}, 5.0, "vision-stall", 9, 1, 600000);
  EXPECT_GE(r.deadline_misses, 2u) << describe(r);
  const SafetyTransition* end = expect_shot_ended(r, {SafetyReason::kVisionDeadlinesMissed}, 0.0, 1.5);
  ASSERT_NE(end, nullptr);
  EXPECT_GT(end->t_s, flying_s_) << "the shot must end in flight\n" << describe(r);
}

// IMT-009: the operator ends the shot.
TEST_F(FaultMatrix, OperatorEndEndsTheShot) {
  const FlightResult r = fly_with({{FaultKind::kOperatorEnd, kFaultAtS, 0.0, 0.0}}, 5.0, "operator-end");
  expect_shot_ended(r, {SafetyReason::kOperatorEnd}, kFaultAtS, kFaultAtS + 0.5);
}

// IMT-010: 1 % of the FC's bytes corrupted for 3 s: the link's CRCs drop the bad frames, telemetry
// keeps arriving often enough, the shot goes on.
TEST_F(FaultMatrix, CorruptBytesLinkSurvives) {
  const FlightResult clean = fly_with({}, 6.0, "corrupt-control");
  const std::uint32_t clean_pushes = film_app().link().telemetry_pushes;
  const FlightResult r = fly_with({{FaultKind::kCorruptBytes, kFaultAtS, 3.0, 0.01}}, 6.0, "corrupt");
  const std::uint32_t pushes = film_app().link().telemetry_pushes;
  std::printf("telemetry pushes decoded: %u clean, %u with 1 %% of bytes corrupted for 3 s\n", clean_pushes, pushes);
  // The corruption must have cost frames (about 100 bytes a push: roughly 60 % of them in 3 s), or
  // this test shows nothing.
  EXPECT_LT(pushes + 50, clean_pushes);
  EXPECT_EQ(clean.final_state, SafetyState::kActive) << describe(clean);
  EXPECT_EQ(r.final_state, SafetyState::kActive) << describe(r);
  EXPECT_FALSE(has_state(r, SafetyState::kEnded)) << describe(r);
  EXPECT_FALSE(has_state(r, SafetyState::kSilent)) << describe(r);
  EXPECT_FALSE(has_state(r, SafetyState::kHold)) << describe(r);
  EXPECT_EQ(r.final_phase, film::app::LinkPhase::kFlying) << describe(r);
}

// IMT-014: the flight log of a flight with a fault replays with 0 mismatches and the same digest.
TEST_F(FaultMatrix, FlightLogReplaysExactly) {
  const FlightResult r = fly_with({{FaultKind::kSubjectHidden, kFaultAtS, 1.5, 0.0}}, 6.0, "replay");
  ASSERT_NE(r.digest, 0u);
  register_film_app();
  rt::ReplayReport report;
  ASSERT_TRUE(replay_log(log_path_, report)) << report.error;
  EXPECT_TRUE(report.ran);
  EXPECT_GT(report.outputs, 0u);
  EXPECT_EQ(report.mismatches, 0u) << report.first_mismatch;
  EXPECT_EQ(report.missing_outputs, 0u);
  EXPECT_EQ(report.digest, r.digest);
  EXPECT_EQ(report.logged_digest, r.digest);
}

}  // namespace
}  // namespace imitfilm::imitation::testing
