// IMT-040..IMT-042: the scratch baseline of `imitfilm closed-loop` (tools/imitation/README.md): an
// action network trained from scratch on the demo alone (models/trainer/scratch.hpp) flies in closed
// loop through film::app::ActionNetOverride, with the shipped encoders and style network; its log
// replays exactly with the same override, and without it or with other networks is refused with
// the reason (the log names the blobs it flew by their CRC-32s, FAPP-052); and the override path
// itself changes nothing when it is handed the shipped action network.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "film/style/style_file.hpp"
#include "models/features/extract.hpp"
#include "models/trainer/scratch.hpp"
#include "models/weights/shipped.hpp"
#include "tests/imitation/flight_fixture.hpp"
#include "tools/imitation/imitation_job.hpp"

namespace imitfilm::imitation {
namespace {

constexpr double kFlightS = 5.0;

class ImitationScratchBaseline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    register_film_app();
    dir_ = new std::string(testing::make_temp_dir("scratch"));
    // The orbiting demo (12 s), one segment of kFlightS: the flight imitates that segment.
    style_ = new std::vector<std::uint8_t>(testing::orbiting_style_file(*dir_, kFlightS, 12.0));
  }
  static void TearDownTestSuite() {
    testing::remove_tree(*dir_);
    delete dir_;
    delete style_;
  }
  FlightResult fly_with(const std::vector<std::vector<std::uint8_t>>& override_blobs, const char* name) {
    FlightSetup s;
    s.style_file = *style_;
    s.scene_seed = 5;
    s.max_flight_s = kFlightS;
    s.keep_frames = false;
    s.log_path = *dir_ + "/" + name + ".log";
    s.action_override = override_blobs;
    return fly(s);
  }
  static std::string* dir_;
  static std::vector<std::uint8_t>* style_;
};
std::string* ImitationScratchBaseline::dir_ = nullptr;
std::vector<std::uint8_t>* ImitationScratchBaseline::style_ = nullptr;

TEST_F(ImitationScratchBaseline, ScratchNetworkFliesAndItsLogReplaysWithIt) {  // IMT-040, IMT-041
  std::uint64_t digest = 0;
  std::string error;
  const auto shipped = models::trainer::load_shipped_float_models(digest, error);
  ASSERT_NE(shipped, nullptr) << error;
  const models::features::ClipFeatures demo = models::features::extract_clip(*dir_ + "/demo.json");
  // The network names the encoders and style network it flies with, as the style file does.
  film::StyleFile style;
  ASSERT_EQ(film::decode_style_file(style_->data(), style_->size(), style), film::StyleFileStatus::kOk);
  models::trainer::ScratchConfig cfg;
  const models::trainer::ScratchResult net =
      models::trainer::train_scratch_segment(*shipped, style.model_digest, demo, 0, demo.snippets(), cfg);
  ASSERT_TRUE(net.ok) << net.error;
  std::printf("[IMT-040] %d tuples, loss %.4f -> %.4f, %.2f s training + %.3f s quantisation\n", net.tuples,
              net.initial_loss, net.final_loss, net.train_s, net.quantize_s);
  const std::vector<std::vector<std::uint8_t>> blobs{net.blob};
  const FlightResult r = fly_with(blobs, "scratch");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GE(r.stats.actions, 3u) << testing::describe(r);  // one a second from the first snippet (2 s)
  EXPECT_EQ(r.deadline_misses, 0u);
  EXPECT_GT(testing::min_subject_distance_m(r), 2.5);
  const testing::SetpointScan scan = testing::scan_setpoints(*dir_ + "/scratch.log");
  EXPECT_TRUE(scan.error.empty()) << scan.error;
  EXPECT_EQ(scan.out_of_limits, 0u) << scan.first_bad;
  // Replay with the same networks: every output again. Without them, or with the shipped action
  // network in their place, it is refused before any output, with the reason (FAPP-052).
  rt::ReplayReport with{};
  ASSERT_TRUE(replay_log(*dir_ + "/scratch.log", with, &blobs)) << with.error;
  EXPECT_EQ(with.mismatches, 0u);
  EXPECT_EQ(with.digest, r.digest);
  rt::ReplayReport without{};
  EXPECT_FALSE(replay_log(*dir_ + "/scratch.log", without));
  EXPECT_NE(std::string(without.error).find("flown with substitute action networks"), std::string::npos) << without.error;
  EXPECT_EQ(without.outputs, 0u);
  const std::vector<std::vector<std::uint8_t>> other{
      std::vector<std::uint8_t>(kShippedQuantBlob, kShippedQuantBlob + kShippedQuantBlob_size)};
  rt::ReplayReport wrong{};
  EXPECT_FALSE(replay_log(*dir_ + "/scratch.log", wrong, &other));
  EXPECT_NE(std::string(wrong.error).find("not the ones the log was flown with"), std::string::npos) << wrong.error;
  // A bad override is a clear error and never a flight.
  std::vector<std::vector<std::uint8_t>> bad{net.blob};
  bad[0][bad[0].size() / 3] ^= 0x10;
  const FlightResult refused = fly_with(bad, "refused");
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.error.find("substitute action networks were refused"), std::string::npos) << refused.error;
  EXPECT_EQ(refused.ticks, 0u);
}

TEST_F(ImitationScratchBaseline, ShippedNetworkAsOverrideFliesTheSameBits) {  // IMT-042
  // The shipped quantised blob read as an action blob is the shipped action network: the override
  // path (blob reading, IntActionNet, per-segment pick) must then give the plain flight's digest.
  const std::vector<std::vector<std::uint8_t>> shipped{
      std::vector<std::uint8_t>(kShippedQuantBlob, kShippedQuantBlob + kShippedQuantBlob_size)};
  const FlightResult plain = fly_with({}, "plain");
  const FlightResult same = fly_with(shipped, "shipped-override");
  ASSERT_TRUE(plain.ok) << plain.error;
  ASSERT_TRUE(same.ok) << same.error;
  EXPECT_EQ(plain.digest, same.digest);
  EXPECT_GE(plain.stats.actions, 3u);
  EXPECT_EQ(plain.stats.actions, same.stats.actions);
}

}  // namespace
}  // namespace imitfilm::imitation
