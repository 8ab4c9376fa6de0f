// IMT-100..IMT-103: other models than the shipped ones (tools/imitation/model_set.hpp, `--models DIR`):
// the demo is read, flown, judged and replayed with them; refused folders say why and change nothing.
// The "other models" are the shipped networks with the classifier's orbiting bias raised, written
// as a quantised blob naming another training-data digest, as `imitfilm train` would write them.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdio>
#include <string>
#include <vector>

#include "film/style/style_file.hpp"
#include "models/features/extract.hpp"
#include "models/nets/quant_blob.hpp"
#include "models/weights/shipped.hpp"
#include "rt/replay.hpp"
#include "sim/dataset/clip.hpp"
#include "sim/dataset/clip_writer.hpp"
#include "tests/imitation/flight_fixture.hpp"
#include "tools/imitation/imitation_job.hpp"
#include "tools/imitation/model_set.hpp"
#include "tools/imitation/style_extract.hpp"

namespace imitfilm::imitation {
namespace {

constexpr int kOrbiting = 3;

// The shipped blob's training-data digest, and what a style file made with the shipped networks names.
std::uint64_t shipped_data_digest() {
  static models::nets::QuantModels q;
  models::blob::BlobHeader h;
  EXPECT_EQ(models::weights::load_shipped(q, &h), models::blob::BlobStatus::kOk);
  return h.data_digest;
}
std::uint64_t shipped_style_digest() {
  static models::nets::QuantModels q;
  models::blob::BlobHeader h;
  EXPECT_EQ(models::weights::load_shipped(q, &h), models::blob::BlobStatus::kOk);
  return models::nets::style_models_digest(q, h.data_digest);
}

// DIR/quant.imfb: the shipped networks, the orbiting logit's bias raised by `orbit_bias` (in the
// classifier's int32 accumulator units), naming `digest`; `bad_layer` puts a weight outside
// [-127, 127]. Returns what a style file made with them names (NETS-031).
std::uint64_t write_models(const std::string& dir, std::uint64_t digest, std::int32_t orbit_bias, bool bad_layer = false) {
  static models::nets::QuantModels q;
  EXPECT_EQ(models::weights::load_shipped(q, nullptr), models::blob::BlobStatus::kOk);
  q.cls.bias[kOrbiting] += orbit_bias;
  if (bad_layer) q.cls.w[0] = -128;
  std::vector<std::uint8_t> b(models::nets::quant_blob_capacity());
  std::size_t n = 0;
  EXPECT_EQ(models::nets::write_quant_blob(q, digest, 11, b.data(), b.size(), n), models::blob::BlobStatus::kOk);
  std::FILE* f = std::fopen((dir + "/quant.imfb").c_str(), "wb");
  EXPECT_NE(f, nullptr);
  if (f != nullptr) {
    EXPECT_EQ(std::fwrite(b.data(), 1, n, f), n);
    std::fclose(f);
  }
  return models::nets::style_models_digest(q, digest);
}

class ModelSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::make_temp_dir("model_set");
    ASSERT_FALSE(dir_.empty());
    use_shipped_models();
  }
  void TearDown() override {
    use_shipped_models();  // later tests in this binary read with the shipped models
    testing::remove_tree(dir_);
  }
  // An 8 s orbiting demo (seed 3), rendered once into the test's folder; its features.
  models::features::ClipFeatures demo() {
    sim::ClipSpec spec;
    spec.style = sim::Style::kOrbiting;
    spec.seed = 3;
    spec.duration_s = 8.0;
    sim::Clip clip(spec);
    const std::string video = dir_ + "/demo.avi";
    sim::ClipWriteOptions options;
    options.luma = sim::LumaFormat::kY8;
    sim::write_clip(clip, video, options);
    labels_ = sim::clip_files_for(video, sim::LumaFormat::kY8).labels;
    return models::features::extract_clip(labels_);
  }
  std::string dir_, labels_;
};

TEST_F(ModelSetTest, IMT100_TheDemoIsReadWithTheModelsInUse) {
  const models::features::ClipFeatures c = demo();
  const StyleExtraction shipped = classify_features(c.fg, c.bg, c.frames, 4.0, true, &c.action);
  EXPECT_EQ(shipped.file.model_digest, shipped_style_digest());
  EXPECT_TRUE(models_in_use().dir.empty());
  EXPECT_EQ(models_override(), nullptr);
  EXPECT_EQ(models_data_digest(), shipped_data_digest());
  const std::uint64_t other = shipped_data_digest() ^ 0x77;
  const std::uint64_t other_style = write_models(dir_, other, 1 << 20);
  use_models_from(dir_);
  EXPECT_EQ(models_in_use().dir, dir_);
  EXPECT_EQ(models_in_use().data_digest, other);
  EXPECT_EQ(models_data_digest(), other);
  ASSERT_NE(models_override(), nullptr);
  EXPECT_NE(models_description().find(dir_), std::string::npos);
  const StyleExtraction theirs = classify_features(c.fg, c.bg, c.frames, 4.0, true, &c.action);
  EXPECT_EQ(theirs.file.model_digest, other_style);
  ASSERT_EQ(theirs.curve.size(), shipped.curve.size());
  for (std::size_t k = 0; k < theirs.curve.size(); ++k) {
    EXPECT_GT(theirs.curve[k][kOrbiting], shipped.curve[k][kOrbiting]) << "snippet " << k << ": not the raised orbiting bias";
  }
  // Back to the shipped models: the very same reading as before.
  use_shipped_models();
  const StyleExtraction again = classify_features(c.fg, c.bg, c.frames, 4.0, true, &c.action);
  EXPECT_EQ(again.file.model_digest, shipped_style_digest());
  for (std::size_t k = 0; k < again.curve.size(); ++k) EXPECT_EQ(again.curve[k], shipped.curve[k]) << k;
}

TEST_F(ModelSetTest, IMT101_AFlightFliesAndReplaysWithTheModelsItWasGiven) {
  const std::uint64_t other = shipped_data_digest() ^ 0x99;
  write_models(dir_, other, 0);  // the shipped networks under another digest: the same flight bits
  const std::vector<std::uint8_t> shipped_style = testing::orbiting_style_file(dir_, 3.0, 8.0);
  use_models_from(dir_);
  FlightSetup setup;
  setup.style_file = testing::orbiting_style_file(dir_, 3.0, 8.0);
  setup.scene_seed = 7;
  setup.log_path = dir_ + "/flight.log";
  setup.keep_frames = false;
  const FlightResult r = fly(setup);
  ASSERT_TRUE(r.ok) << testing::describe(r);
  register_film_app();
  rt::ReplayReport with;
  ASSERT_TRUE(replay_log(setup.log_path, with)) << with.error;
  EXPECT_EQ(with.mismatches, 0u) << with.first_mismatch;
  EXPECT_EQ(with.digest, r.digest);
  // A style file of the shipped models does not fly with other models: refused, no flight.
  FlightSetup wrong = setup;
  wrong.style_file = shipped_style;
  wrong.log_path = dir_ + "/wrong.log";
  const FlightResult refused = fly(wrong);
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.error.find("model digest differs"), std::string::npos) << refused.error;
  // With the shipped models the log does not replay, and says why.
  use_shipped_models();
  rt::ReplayReport without;
  EXPECT_FALSE(replay_log(setup.log_path, without));
  EXPECT_NE(std::string(without.error).find("model digest differs"), std::string::npos) << without.error;
}

TEST_F(ModelSetTest, IMT102_BadFoldersAreRefusedAndChangeNothing) {
  const std::uint64_t other = shipped_data_digest() ^ 0x55;
  write_models(dir_, other, 0);
  use_models_from(dir_);
  const std::uint32_t generation = models_in_use().generation;
  const auto refused_with = [&](const std::string& folder, const char* says) {
    const std::string why = testing::error_of([&] { use_models_from(folder); });
    EXPECT_NE(why.find(says), std::string::npos) << folder << ": " << why;
    EXPECT_EQ(models_in_use().dir, dir_) << folder;  // the choice before stays
    EXPECT_EQ(models_in_use().generation, generation) << folder;
  };
  refused_with(dir_ + "/none", "cannot read the models");
  refused_with("", "--models wants the folder");
  const std::string bad = dir_ + "/bad";
  ASSERT_EQ(::mkdir(bad.c_str(), 0755), 0);
  {  // a truncated blob
    std::FILE* in = std::fopen((dir_ + "/quant.imfb").c_str(), "rb");
    ASSERT_NE(in, nullptr);
    std::vector<unsigned char> b(4096);
    const std::size_t n = std::fread(b.data(), 1, b.size(), in);
    std::fclose(in);
    std::FILE* out = std::fopen((bad + "/quant.imfb").c_str(), "wb");
    ASSERT_NE(out, nullptr);
    std::fwrite(b.data(), 1, n, out);
    std::fclose(out);
  }
  refused_with(bad, "not a usable quantised model blob");
  write_models(bad, other, 0, true);
  refused_with(bad, "the integer runtime refuses");
}

}  // namespace
}  // namespace imitfilm::imitation
