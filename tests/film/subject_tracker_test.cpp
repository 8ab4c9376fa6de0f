// PER-001..PER-006 median-flow subject tracking on the project's KLT: follows a textured subject
// that moves and grows over a different background, reports loss, refuses bad boxes, and stays on a
// flat, thin subject that the camera holds still while the textured ground slides past (also one
// narrower than the KLT window), and repeats itself when started again.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "film/perception/subject_tracker.hpp"
#include "synthetic_frames.hpp"

namespace imitfilm::film {
namespace {

TEST(SubjectTracker, PER001_FollowsATranslatingAndGrowingSubject) {
  auto prev = std::make_unique<klt::Pyramid>();
  auto next = std::make_unique<klt::Pyramid>();
  std::vector<std::uint8_t> a, b;
  klt::KltParams p;
  SubjectTracker tr;
  float cx = 250, cy = 220, w = 60, h = 120, s = 1.0f;
  ASSERT_TRUE(tr.set_box({cx, cy, w, h}, kW, kH));
  render(a, cx, cy, w, h, s);
  ASSERT_EQ(prev->build({a.data(), kW, kH, kW}, p.levels, p.win), klt::Status::kOk);
  for (int f = 0; f < 10; ++f) {
    cx += 4.0f;
    cy -= 1.5f;
    s *= 1.03f;
    render(b, cx, cy, w * s, h * s, s);
    ASSERT_EQ(next->build({b.data(), kW, kH, kW}, p.levels, p.win), klt::Status::kOk);
    ASSERT_EQ(tr.step(*prev, *next, p), TrackerState::kTracking) << "frame " << f;
    std::swap(prev, next);
  }
  EXPECT_NEAR(tr.box().cx, cx, 1.5f);
  EXPECT_NEAR(tr.box().cy, cy, 1.5f);
  EXPECT_NEAR(tr.box().h / 120.0f, s, 0.04f);
  EXPECT_GE(tr.reliable_points(), 8);
}

TEST(SubjectTracker, PER002_ASubjectThatVanishesIsLost) {
  auto prev = std::make_unique<klt::Pyramid>();
  auto next = std::make_unique<klt::Pyramid>();
  std::vector<std::uint8_t> a, b;
  klt::KltParams p;
  SubjectTracker tr;
  ASSERT_TRUE(tr.set_box({300, 240, 60, 120}, kW, kH));
  render(a, 300, 240, 60, 120, 1.0f);
  render(b, 300, 240, 0, 0, 1.0f);  // gone: only background, which does not move with the box's texture
  // Replace the background under the box by a flat area so the points have nothing to lock on to.
  for (int y = 140; y < 340; ++y)
    for (int x = 230; x < 370; ++x) b[y * kW + x] = 128;
  ASSERT_EQ(prev->build({a.data(), kW, kH, kW}, p.levels, p.win), klt::Status::kOk);
  ASSERT_EQ(next->build({b.data(), kW, kH, kW}, p.levels, p.win), klt::Status::kOk);
  EXPECT_EQ(tr.step(*prev, *next, p), TrackerState::kLost);
  // A box smaller than the window with box-sized windows (PER-006): lost on the first pass, tracked
  // again with the full window, lost again, and the step's work counts both passes.
  std::vector<std::uint8_t> c, d;
  render(c, 300, 240, 12, 18, 1.0f);
  render(d, 300, 240, 0, 0, 1.0f);
  for (int y = 140; y < 340; ++y)
    for (int x = 230; x < 370; ++x) d[y * kW + x] = 128;
  ASSERT_EQ(prev->build({c.data(), kW, kH, kW}, p.levels, p.win), klt::Status::kOk);
  ASSERT_EQ(next->build({d.data(), kW, kH, kW}, p.levels, p.win), klt::Status::kOk);
  SubjectTrackerConfig sized;
  sized.box_sized_windows = true;
  ASSERT_TRUE(tr.configure(sized));
  ASSERT_TRUE(tr.set_box({300, 240, 12, 18}, kW, kH));
  EXPECT_EQ(tr.step(*prev, *next, p), TrackerState::kLost);
  const std::uint32_t one_pass = 2 * (SubjectTrackerConfig{}.grid * SubjectTrackerConfig{}.grid + SubjectTracker::kRingPoints);
  EXPECT_EQ(tr.work_last_step(), 2 * one_pass);
  ASSERT_TRUE(tr.configure(SubjectTrackerConfig{}));
  ASSERT_TRUE(tr.set_box({300, 240, 12, 18}, kW, kH));
  EXPECT_EQ(tr.step(*prev, *next, p), TrackerState::kLost);
  EXPECT_EQ(tr.work_last_step(), one_pass);
}

TEST(SubjectTracker, PER003_BadBoxesAreRefused) {
  SubjectTracker tr;
  EXPECT_FALSE(tr.set_box({10, 10, 40, 40}, kW, kH));       // sticks out of the image
  EXPECT_FALSE(tr.set_box({300, 200, 2, 2}, kW, kH));       // too small
  EXPECT_FALSE(tr.set_box({NAN, 200, 40, 40}, kW, kH));
  EXPECT_EQ(tr.state(), TrackerState::kNoBox);
  EXPECT_FALSE(tr.configure({1, 0.1f, 8, 1.35f, 6.0f}));
  SubjectTrackerConfig bad;
  bad.fine_levels = -1;
  EXPECT_FALSE(tr.configure(bad));
  bad = SubjectTrackerConfig{};
  bad.background_tol = NAN;
  EXPECT_FALSE(tr.configure(bad));
}

// A filmed person as the renderer draws one: flat shades (no texture of its own), a silhouette that
// fills about half of its box (torso, head, two legs), over the textured ground shifted by pan_px.
void render_person(std::vector<std::uint8_t>& img, float cx, float cy, float w, float h, float pan_px) {
  render(img, cx, cy, 0, 0, 1.0f, pan_px);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const float u = (static_cast<float>(x) - cx) / w, v = (static_cast<float>(y) - cy) / h;  // -0.5..0.5 in the box
      const bool head = u * u + (v + 0.4f) * (v + 0.4f) * 4.0f < 0.02f;
      const bool torso = std::abs(u) < 0.3f && v > -0.3f && v < 0.1f;
      const bool legs = v >= 0.1f && v < 0.5f && std::abs(u) > 0.05f && std::abs(u) < 0.22f;
      if (head) img[y * kW + x] = 30;
      if (torso) img[y * kW + x] = 70;
      if (legs) img[y * kW + x] = 45;
    }
  }
}

// Tracks the still person of render_person over ground panning 5 px a frame for 12 frames; returns
// how far the box's centre ended from the person's and its height over the true height.
void track_still_person_over_panning_ground(const SubjectTrackerConfig& cfg, float& centre_error_px, float& height_ratio,
                                            float w = 26, float h = 64, float pan_px_per_frame = 5.0f) {
  auto prev = std::make_unique<klt::Pyramid>();
  auto next = std::make_unique<klt::Pyramid>();
  std::vector<std::uint8_t> img;
  klt::KltParams p;
  SubjectTracker tr;
  ASSERT_TRUE(tr.configure(cfg));
  const float cx = 320, cy = 240;
  ASSERT_TRUE(tr.set_box({cx, cy, w, h}, kW, kH));
  render_person(img, cx, cy, w, h, 0.0f);
  ASSERT_EQ(prev->build({img.data(), kW, kH, kW}, p.levels, p.win), klt::Status::kOk);
  for (int f = 1; f <= 12 && tr.state() == TrackerState::kTracking; ++f) {
    render_person(img, cx, cy, w, h, pan_px_per_frame * static_cast<float>(f));
    ASSERT_EQ(next->build({img.data(), kW, kH, kW}, p.levels, p.win), klt::Status::kOk);
    tr.step(*prev, *next, p);
    std::swap(prev, next);
  }
  centre_error_px = tr.state() == TrackerState::kTracking ? std::hypot(tr.box().cx - cx, tr.box().cy - cy) : 1e9f;
  height_ratio = tr.box().h / h;
}

TEST(SubjectTracker, PER004_StaysOnAFlatSubjectWhileTheGroundSlidesPast) {
  float err = 0, ratio = 0;
  track_still_person_over_panning_ground(SubjectTrackerConfig{}, err, ratio);
  EXPECT_LT(err, 4.0f);  // measured 2.4 px after a 60 px pan
  EXPECT_NEAR(ratio, 1.0f, 0.1f);
  // The same with the tracker as it was before the background ring and the base-level tracking (the
  // full pyramid, every point kept): the box goes with the ground. This is what the test guards.
  SubjectTrackerConfig old;
  old.reject_background = false;
  old.fine_levels = 3;
  float old_err = 0, old_ratio = 0;
  track_still_person_over_panning_ground(old, old_err, old_ratio);
  std::printf("PER-004: box centre %.2f px off, height x%.3f (without ring and base level: %.2f px, x%.3f)\n", err, ratio, old_err,
              old_ratio);
  EXPECT_GT(old_err, 10.0f);
}

// PER-006: a person narrower than the KLT window (10 x 36 px; the window is 21), the ground sliding
// past 2 px a frame: with windows the size of the box (box_sized_windows, the video path's setting)
// its points see more of the person than of the ground, and the box stays on it; with the full
// window most of each window is ground. (At 3 and 4 px a frame both drift: 12 and 23 px against 26
// and 37 px after 12 frames.)
TEST(SubjectTracker, PER006_BoxSizedWindowsKeepASmallFlatSubject) {
  SubjectTrackerConfig sized;
  sized.box_sized_windows = true;
  float err = 0, ratio = 0, full_err = 0, full_ratio = 0;
  track_still_person_over_panning_ground(sized, err, ratio, 10, 36, 2.0f);
  track_still_person_over_panning_ground(SubjectTrackerConfig{}, full_err, full_ratio, 10, 36, 2.0f);
  std::printf("PER-006: 10 x 36 px person: box centre %.2f px off, height x%.3f (full window: %.2f px, x%.3f)\n", err, ratio,
              full_err, full_ratio);
  EXPECT_LT(err, 5.0f);  // measured 3.20 px (full window 13.18 px) after a 24 px pan
  EXPECT_NEAR(ratio, 1.0f, 0.15f);
  EXPECT_GT(full_err, 10.0f);
  // A box as large as the window is tracked as before, bit for bit.
  float big_err = 0, big_ratio = 0, big_full_err = 0, big_full_ratio = 0;
  track_still_person_over_panning_ground(sized, big_err, big_ratio, 26, 64);
  track_still_person_over_panning_ground(SubjectTrackerConfig{}, big_full_err, big_full_ratio, 26, 64);
  EXPECT_EQ(big_err, big_full_err);
  EXPECT_EQ(big_ratio, big_full_ratio);
}

// PER-005: a track started again (reset, or configure, then the same first box) gives the same boxes
// bit for bit as the first time: the one piece of history a step uses (the box's last move) is
// forgotten, so a flight and its replay in the same process agree.
TEST(SubjectTracker, PER005_ATrackStartedAgainRepeatsItselfBitForBit) {
  auto prev = std::make_unique<klt::Pyramid>();
  auto next = std::make_unique<klt::Pyramid>();
  std::vector<std::uint8_t> img;
  klt::KltParams p;
  SubjectTracker tr;
  const PixelBox first{320, 240, 26, 64};
  // A textured subject moves right 9 px a frame over ground panning 2 px a frame: the track ends 72
  // px from where it began, so a last move left over from it would be large, and the next first step
  // would take the full pyramid instead of the base level a new track starts on.
  const auto run = [&](std::vector<float>& out) {
    ASSERT_TRUE(tr.set_box(first, kW, kH));
    render(img, first.cx, first.cy, first.w, first.h, 1.0f, 0.0f);
    ASSERT_EQ(prev->build({img.data(), kW, kH, kW}, p.levels, p.win), klt::Status::kOk);
    for (int f = 1; f <= 8; ++f) {
      render(img, first.cx + 9.0f * static_cast<float>(f), first.cy, first.w, first.h, 1.0f, 2.0f * static_cast<float>(f));
      ASSERT_EQ(next->build({img.data(), kW, kH, kW}, p.levels, p.win), klt::Status::kOk);
      tr.step(*prev, *next, p);
      out.insert(out.end(), {tr.box().cx, tr.box().cy, tr.box().w, tr.box().h});
      std::swap(prev, next);
    }
  };
  std::vector<float> a, b, c;
  run(a);
  ASSERT_EQ(tr.state(), TrackerState::kTracking);
  tr.reset();
  EXPECT_EQ(tr.state(), TrackerState::kNoBox);
  run(b);
  ASSERT_TRUE(tr.configure(SubjectTrackerConfig{}));
  run(c);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  // Without the reset (a box given while tracking, as a detector gives one) the last move is kept:
  // here the first step then takes the full pyramid and comes out otherwise. This is why
  // FrontEnd::start resets.
  std::vector<float> d;
  ASSERT_EQ(tr.state(), TrackerState::kTracking);
  run(d);
  EXPECT_NE(a, d);
  // It followed the subject (measured 66 of its 72 px: the first step, on the base level, falls
  // short of a 9 px move; what it lost then it does not make up).
  EXPECT_NEAR(a[a.size() - 4], first.cx + 72.0f, 10.0f);
}

}  // namespace
}  // namespace imitfilm::film
