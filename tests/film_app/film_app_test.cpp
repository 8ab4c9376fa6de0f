// FAPP-030..FAPP-033: FilmApp on the host-sim board's table with no devices, on virtual time:
// configure() refuses what a flight cannot start with; with nothing connected the app runs without
// commanding anything; its configuration record round-trips through write_config and
// configure_for_replay, and garbage is refused with a message. FAPP-034: substitute action networks
// (ActionNetOverride) are checked at configure time; a bad one is refused with a status that says why.
// FAPP-051: other models in place of the shipped ones (ModelsOverride), checked the same way.
// FAPP-052: the config record names the substitute networks flown, and a replay needs them.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "boards/host-sim/board.hpp"
#include "film/app/film_app.hpp"
#include "film_app_test_util.hpp"
#include "models/nets/quant_blob.hpp"
#include "models/weights/shipped.hpp"
#include "rt/crc32.hpp"
#include "rt/log_reader.hpp"
#include "rt/log_writer.hpp"
#include "rt/virtual_executor.hpp"

namespace imitfilm::film::app {
namespace {

FilmApp& app() {
  static FilmApp a;  // ~11 MiB: static storage, as on the board
  return a;
}

// The shipped blob's training-data digest (what a models blob names; style files and substitute
// action networks name shipped_digest()).
std::uint64_t shipped_data_digest() {
  static models::nets::QuantModels q;
  static std::uint64_t digest = 0;
  static bool loaded = false;
  if (!loaded) {
    models::blob::BlobHeader h;
    EXPECT_EQ(models::weights::load_shipped(q, &h), models::blob::BlobStatus::kOk);
    digest = h.data_digest;
    loaded = true;
  }
  return digest;
}

// What a style file made with the shipped networks, or with them under another data digest, names
// (models/nets style_models_digest, NETS-031).
std::uint64_t style_digest_of_shipped_networks(std::uint64_t data_digest) {
  static models::nets::QuantModels q;
  EXPECT_EQ(models::weights::load_shipped(q, nullptr), models::blob::BlobStatus::kOk);
  return models::nets::style_models_digest(q, data_digest);
}
std::uint64_t shipped_digest() { return style_digest_of_shipped_networks(shipped_data_digest()); }
// A sibling set: trained on the same data, another style network (its classifier's first bias
// raised, as shipped_as_blob's other_classifier makes it).
std::uint64_t sibling_style_digest() {
  static models::nets::QuantModels q;
  EXPECT_EQ(models::weights::load_shipped(q, nullptr), models::blob::BlobStatus::kOk);
  q.cls.bias[0] += 1000;
  return models::nets::style_models_digest(q, shipped_data_digest());
}

FilmConfig& valid_config() {
  static FilmConfig c;
  EXPECT_TRUE(testing::make_config(c, shipped_digest()));
  c.inject_task = 0xFFFFFFFFu;  // no overrun injection
  c.inject_every = 0;
  c.inject_cost_us = 0;
  return c;
}

class FilmAppTest : public ::testing::Test {
 protected:
  void SetUp() override { app().set_schedule(boards::host_sim::kSchedule); }
};

TEST_F(FilmAppTest, FAPP030_TheHostSimTableListsTheAppsTasksAndAValidConfigConfigures) {
  ASSERT_EQ(boards::host_sim::kSchedule.n_tasks, kFilmTaskCount);
  EXPECT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kOk);
  EXPECT_EQ(app().config_status(), FilmConfigStatus::kOk);
  EXPECT_EQ(app().style().n_segments, 2u);
  EXPECT_EQ(app().style().model_digest, shipped_digest());
  EXPECT_STREQ(app().name(), "film");
  EXPECT_EQ(&app().schedule(), &boards::host_sim::kSchedule);
  for (std::size_t i = 0; i < kFilmTaskCount; ++i) EXPECT_NE(app().tasks()[i], nullptr) << i;
}

TEST_F(FilmAppTest, FAPP030_StyleFileOfOtherModelsIsRefused) {
  static FilmConfig c;
  ASSERT_TRUE(testing::make_config(c, shipped_digest() ^ 1u));
  EXPECT_EQ(app().configure(c, FilmDevices{}), FilmAppStatus::kStyleMismatch);
  EXPECT_NE(std::string(to_string(FilmAppStatus::kStyleMismatch)).find("imitfilm style"), std::string::npos);
}

TEST_F(FilmAppTest, FAPP030_ScheduleWithOtherTaskNamesOrCountIsRefused) {
  const rt::ScheduleTable& good = boards::host_sim::kSchedule;
  std::array<rt::TaskSpec, kFilmTaskCount> tasks{};
  for (std::size_t i = 0; i < kFilmTaskCount; ++i) tasks[i] = good.tasks[i];
  for (std::size_t renamed : {std::size_t{0}, std::size_t{4}, std::size_t{11}}) {
    std::array<rt::TaskSpec, kFilmTaskCount> t = tasks;
    t[renamed].name = "not_a_film_task";
    const rt::ScheduleTable bad{good.base_period_us, good.groups, good.n_groups, t.data(), t.size(),
                                good.dispatcher_budget_us};
    app().set_schedule(bad);
    EXPECT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kScheduleMismatch) << renamed;
  }
  // Two tasks swapped: the names are all there, the order is not.
  {
    std::array<rt::TaskSpec, kFilmTaskCount> t = tasks;
    std::swap(t[3], t[4]);
    const rt::ScheduleTable bad{good.base_period_us, good.groups, good.n_groups, t.data(), t.size(),
                                good.dispatcher_budget_us};
    app().set_schedule(bad);
    EXPECT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kScheduleMismatch);
  }
  // One task short.
  const rt::ScheduleTable shorter{good.base_period_us, good.groups, good.n_groups, tasks.data(), tasks.size() - 1,
                                  good.dispatcher_budget_us};
  app().set_schedule(shorter);
  EXPECT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kScheduleMismatch);
  app().set_schedule(good);
  EXPECT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kOk);
}

TEST_F(FilmAppTest, FAPP030_BadConfigIsRefusedAndSaysWhy) {
  static FilmConfig c;
  c = valid_config();
  c.subject_height_m = 3.0;
  EXPECT_EQ(app().configure(c, FilmDevices{}), FilmAppStatus::kBadConfig);
  EXPECT_EQ(app().config_status(), FilmConfigStatus::kBadValue);
  c = valid_config();
  c.style_file[kStyleFileHeaderBytes + 3] ^= 0x40;
  EXPECT_EQ(app().configure(c, FilmDevices{}), FilmAppStatus::kBadConfig);
  EXPECT_EQ(app().config_status(), FilmConfigStatus::kBadStyleFile);
  EXPECT_EQ(app().style_status(), StyleFileStatus::kBadCrc);
  c = valid_config();
  c.first_box.cx = 700.0f;
  EXPECT_EQ(app().configure(c, FilmDevices{}), FilmAppStatus::kBadConfig);
}

// The log of a run, in memory.
struct Log {
  static constexpr std::size_t kRingBytes = 1u << 17;
  std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(32u << 20);
  std::vector<std::uint8_t> ring_storage = std::vector<std::uint8_t>(kRingBytes * 5);
  rt::LogRing rings[5];
  rt::MemorySink sink{buffer.data(), buffer.size()};
  rt::FlightLogWriter writer;
  bool open(const char* app_name) {
    if (writer.open(sink, app_name) != rt::LogWriteStatus::kOk) return false;
    for (std::size_t i = 0; i < 5; ++i) {
      rings[i].init(ring_storage.data() + i * kRingBytes, kRingBytes);
      if (writer.add_ring(rings[i]) != rt::LogWriteStatus::kOk) return false;
    }
    return true;
  }
};

TEST_F(FilmAppTest, FAPP031_WithNoDevicesTenVirtualSecondsCommandNothing) {
  ASSERT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kOk);
  static Log log;
  ASSERT_TRUE(log.open(FilmApp::kName));
  rt::VirtualExecutor ex;
  ASSERT_EQ(ex.init(app(), &log.writer, nullptr, boards::host_sim::kName, 1), rt::ExecutorStatus::kOk);
  ASSERT_EQ(ex.run_ticks(1000), rt::ExecutorStatus::kOk);  // 10 s at 100 Hz
  ASSERT_EQ(ex.finish(), rt::ExecutorStatus::kOk);

  // Nothing was commanded, the link never got past activation, the supervisor never engaged.
  EXPECT_EQ(app().link().phase, LinkPhase::kActivating);
  EXPECT_FALSE(app().link().link_up);
  EXPECT_FALSE(app().link().have_telemetry);
  EXPECT_EQ(app().link().setpoints_sent, 0u);
  EXPECT_EQ(app().stats().setpoints_sent, 0u);
  EXPECT_EQ(app().stats().gimbal_sent, 0u);
  EXPECT_EQ(app().stats().frames, 0u);
  EXPECT_GT(app().stats().frames_failed, 0u);  // the vision group ran and found no camera
  EXPECT_EQ(app().safety_state(), SafetyState::kActive);
  EXPECT_EQ(app().last_safety_reason(), SafetyReason::kNone);
  EXPECT_FALSE(app().estimate().valid);
  EXPECT_FALSE(app().vision().have_waypoint);
  EXPECT_FALSE(app().control().command.send);
  // Every group ran at its rate, no task exceeded its work bound or missed a deadline.
  const rt::RtCounters& k = ex.counters();
  EXPECT_EQ(k.jobs[0], 1000u);
  EXPECT_EQ(k.jobs[1], 500u);
  EXPECT_EQ(k.jobs[2], 40u);
  EXPECT_EQ(k.jobs[3], 10u);
  EXPECT_EQ(k.total_deadline_misses(), 0u);
  EXPECT_EQ(k.total_work_bound_exceeded(), 0u);

  // Read the log back: no setpoint or gimbal output, and every safety decision says "send nothing".
  rt::LogReader r;
  ASSERT_EQ(r.open(log.sink.data(), log.sink.size()), rt::LogOpenStatus::kOk);
  EXPECT_STREQ(r.info().app_name, "film");
  std::uint64_t setpoints = 0, gimbal = 0, safety = 0, safety_sent = 0, health = 0, config = 0, records = 0;
  std::uint64_t serial_tx = 0, operator_reads = 0;
  rt::RecordView v;
  while (r.next(v)) {
    ++records;
    const auto type = static_cast<rt::RecordType>(v.header.type);
    if (type == rt::RecordType::kSetpoint) ++setpoints;
    if (type == rt::RecordType::kGimbalCommand) ++gimbal;
    if (type == rt::RecordType::kConfig) ++config;
    if (type == rt::RecordType::kSerialTx) ++serial_tx;
    if (type == rt::RecordType::kInputBytes && v.header.length >= 2 &&
        static_cast<std::uint16_t>(v.payload[0] | (v.payload[1] << 8)) == channel::kOperator) {
      ++operator_reads;
    }
    if (type == rt::RecordType::kState && v.header.length >= 2) {
      const std::uint16_t ch = static_cast<std::uint16_t>(v.payload[0] | (v.payload[1] << 8));
      if (ch == channel::kStateSafety && v.header.length >= 2 + 28) {
        ++safety;
        if (v.payload[2 + 2] != 0) ++safety_sent;
        EXPECT_EQ(v.payload[2 + 0], static_cast<std::uint8_t>(SafetyState::kActive));
      }
      if (ch == channel::kStateHealth) ++health;
    }
  }
  EXPECT_EQ(r.stats().corrupt_spans, 0u);
  EXPECT_EQ(r.stats().log_gaps, 0u);
  EXPECT_EQ(config, 1u);
  EXPECT_EQ(setpoints, 0u);
  EXPECT_EQ(gimbal, 0u);
  EXPECT_EQ(safety, 500u);  // one decision per control job
  EXPECT_EQ(safety_sent, 0u);
  EXPECT_EQ(health, 10u);
  EXPECT_EQ(operator_reads, 500u);  // the buttons are read (and logged) every control job
  // The link kept trying to reach the flight controller (with no port every write reports "closed").
  EXPECT_GT(serial_tx, 0u);
  std::printf("[FAPP-031] 10 s virtual, no devices: %llu log records, %zu bytes, %llu serial writes\n",
              static_cast<unsigned long long>(records), log.sink.size(), static_cast<unsigned long long>(serial_tx));
}

TEST_F(FilmAppTest, FAPP032_ConfigRecordRoundTripsThroughReplayConfiguration) {
  ASSERT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kOk);
  std::vector<std::uint8_t> a(kMaxFilmConfigBytes);
  const std::size_t n = app().write_config(a.data(), a.size());
  ASSERT_EQ(n, kFilmConfigHeaderBytes + valid_config().style_file_size);
  EXPECT_EQ(app().write_config(a.data(), n - 1), 0u);  // does not fit: 0, as rt::App demands
  a.resize(n);
  // The record is exactly the codec's encoding of the configuration.
  std::vector<std::uint8_t> direct(kMaxFilmConfigBytes);
  std::size_t dn = 0;
  ASSERT_EQ(encode_film_config(valid_config(), direct.data(), direct.size(), dn), FilmConfigStatus::kOk);
  direct.resize(dn);
  EXPECT_EQ(a, direct);
  char err[256] = "untouched";
  ASSERT_TRUE(app().configure_for_replay(a.data(), a.size(), err, sizeof err)) << err;
  std::vector<std::uint8_t> b(kMaxFilmConfigBytes);
  b.resize(app().write_config(b.data(), b.size()));
  EXPECT_EQ(a, b);
  EXPECT_EQ(app().style().n_segments, 2u);
}

TEST_F(FilmAppTest, FAPP033_ReplayConfigurationRefusesGarbageWithAMessage) {
  char err[256];
  // Random bytes, an empty record, a truncated record.
  std::vector<std::uint8_t> junk(300);
  std::uint32_t x = 12345;
  for (auto& b : junk) {
    x = x * 1664525u + 1013904223u;
    b = static_cast<std::uint8_t>(x >> 24);
  }
  err[0] = '\0';
  EXPECT_FALSE(app().configure_for_replay(junk.data(), junk.size(), err, sizeof err));
  EXPECT_NE(std::string(err).find("refused"), std::string::npos) << err;
  EXPECT_NE(std::string(err).find(to_string(FilmConfigStatus::kBadMagic)), std::string::npos) << err;
  err[0] = '\0';
  EXPECT_FALSE(app().configure_for_replay(junk.data(), 0, err, sizeof err));
  EXPECT_GT(std::strlen(err), 10u);
  std::vector<std::uint8_t> rec(kMaxFilmConfigBytes);
  std::size_t n = 0;
  ASSERT_EQ(encode_film_config(valid_config(), rec.data(), rec.size(), n), FilmConfigStatus::kOk);
  err[0] = '\0';
  EXPECT_FALSE(app().configure_for_replay(rec.data(), n - 1, err, sizeof err));
  EXPECT_NE(std::string(err).find(to_string(FilmConfigStatus::kTooShort)), std::string::npos) << err;
  // A well-formed record whose style file was made with other models: the app says it cannot replay.
  static FilmConfig other;
  ASSERT_TRUE(testing::make_config(other, shipped_digest() + 1));
  ASSERT_EQ(encode_film_config(other, rec.data(), rec.size(), n), FilmConfigStatus::kOk);
  err[0] = '\0';
  EXPECT_FALSE(app().configure_for_replay(rec.data(), n, err, sizeof err));
  EXPECT_NE(std::string(err).find("cannot replay"), std::string::npos) << err;
  // A tiny error buffer is never overrun.
  char tiny[8];
  std::memset(tiny, 'x', sizeof tiny);
  EXPECT_FALSE(app().configure_for_replay(junk.data(), junk.size(), tiny, 4));
  EXPECT_EQ(tiny[3], '\0');
  EXPECT_EQ(tiny[4], 'x');
}

// The shipped networks as a blob naming `digest`: their action network alone
// (write_quant_action_blob, FAPP-034's substitutes) or all of them (write_quant_blob, FAPP-051's
// other models, as `imitfilm train` writes them); `bad_layer` puts a weight outside [-127, 127].
std::vector<std::uint8_t> shipped_as_blob(std::uint64_t digest, bool whole, bool bad_layer, bool other_classifier = false) {
  static models::nets::QuantModels q;
  EXPECT_EQ(models::weights::load_shipped(q, nullptr), models::blob::BlobStatus::kOk);
  if (bad_layer) q.m2a.w[3] = -128;
  if (other_classifier) q.cls.bias[0] += 1000;  // another style network, trained on the same data
  std::vector<std::uint8_t> b(whole ? models::nets::quant_blob_capacity() : models::nets::quant_action_blob_capacity());
  std::size_t n = 0;
  EXPECT_EQ(whole ? models::nets::write_quant_blob(q, digest, 5, b.data(), b.size(), n)
                  : models::nets::write_quant_action_blob(q, digest, 9, b.data(), b.size(), n),
            models::blob::BlobStatus::kOk);
  b.resize(n);
  return b;
}
std::vector<std::uint8_t> action_blob(std::uint64_t digest, bool bad_layer = false) {
  return shipped_as_blob(digest, false, bad_layer);
}
std::vector<std::uint8_t> models_blob(std::uint64_t digest, bool bad_layer = false) {
  return shipped_as_blob(digest, true, bad_layer);
}

TEST_F(FilmAppTest, FAPP034_BadActionNetworkOverrideIsRefusedAndSaysWhy) {
  // A substitute names the encoders and style network it was made for (their style_models_digest).
  const std::vector<std::uint8_t> good = action_blob(shipped_digest());
  const std::vector<std::uint8_t> other = action_blob(shipped_digest() + 1);
  const std::vector<std::uint8_t> data_digest_only = action_blob(shipped_data_digest());
  const std::vector<std::uint8_t> bad_layer = action_blob(shipped_digest(), true);
  std::vector<std::uint8_t> damaged = good;
  damaged[damaged.size() / 2] ^= 0x40;
  std::vector<std::uint8_t> garbage(300, 0x5A);
  ActionNetOverride o;
  const auto refused = [&](ActionOverrideStatus want, const char* what) {
    app().set_action_override(&o);
    EXPECT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kActionOverrideRefused) << what;
    EXPECT_EQ(app().action_override_status(), want) << what << ": " << to_string(app().action_override_status());
    EXPECT_GT(std::strlen(to_string(app().action_override_status())), 20u);
    app().set_action_override(nullptr);
  };
  // The style file has 2 segments: 1 or 2 networks, nothing else.
  o.count = 0;
  refused(ActionOverrideStatus::kBadCount, "no entries");
  o = ActionNetOverride{};
  for (std::size_t i = 0; i < 3; ++i) {
    o.blob[i] = good.data();
    o.size[i] = good.size();
  }
  o.count = 3;
  refused(ActionOverrideStatus::kBadCount, "3 networks for 2 segments");
  o.count = 2;
  o.blob[1] = garbage.data();
  o.size[1] = garbage.size();
  refused(ActionOverrideStatus::kBadBlob, "garbage");
  EXPECT_EQ(app().action_override_entry(), 1u);
  EXPECT_EQ(app().action_override_blob_status(), models::blob::BlobStatus::kBadMagic);
  o.blob[1] = damaged.data();
  o.size[1] = damaged.size();
  refused(ActionOverrideStatus::kBadBlob, "damaged");
  EXPECT_EQ(app().action_override_blob_status(), models::blob::BlobStatus::kBadCrc);
  o.blob[1] = good.data();
  o.size[1] = good.size() - 1;
  refused(ActionOverrideStatus::kBadBlob, "truncated");
  o.blob[1] = nullptr;
  refused(ActionOverrideStatus::kBadBlob, "null");
  o.blob[1] = other.data();
  o.size[1] = other.size();
  refused(ActionOverrideStatus::kOtherModels, "other models");
  o.blob[1] = data_digest_only.data();
  o.size[1] = data_digest_only.size();
  refused(ActionOverrideStatus::kOtherModels, "named by the training data's digest alone");
  // A whole models blob is named by its own encoders and style network: the shipped one serves, a
  // sibling trained on the same data with another style network does not.
  const std::vector<std::uint8_t> whole_sibling = shipped_as_blob(shipped_data_digest(), true, false, true);
  o.blob[1] = whole_sibling.data();
  o.size[1] = whole_sibling.size();
  refused(ActionOverrideStatus::kOtherModels, "a whole blob of a sibling set");
  o.blob[1] = bad_layer.data();
  o.size[1] = bad_layer.size();
  refused(ActionOverrideStatus::kLayerRefused, "weight -128");
  // The replay configuration applies the override too, and says why it cannot replay.
  std::vector<std::uint8_t> rec(kMaxFilmConfigBytes);
  std::size_t n = 0;
  ASSERT_EQ(encode_film_config(valid_config(), rec.data(), rec.size(), n), FilmConfigStatus::kOk);
  app().set_action_override(&o);
  char err[256] = "";
  EXPECT_FALSE(app().configure_for_replay(rec.data(), n, err, sizeof err));
  EXPECT_NE(std::string(err).find("substitute action networks"), std::string::npos) << err;
  // Good ones: one per segment (here an action blob and the shipped whole blob), or one for all;
  // nullptr again flies the shipped network.
  const std::vector<std::uint8_t> whole_shipped = models_blob(shipped_data_digest());
  o.blob[1] = whole_shipped.data();
  o.size[1] = whole_shipped.size();
  EXPECT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kOk) << to_string(app().action_override_status());
  o.blob[1] = good.data();
  o.size[1] = good.size();
  EXPECT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kOk);
  EXPECT_TRUE(app().action_overridden());
  o.count = 1;
  EXPECT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kOk);
  EXPECT_TRUE(app().action_overridden());
  EXPECT_TRUE(app().configure_for_replay(rec.data(), n, err, sizeof err)) << err;
  app().set_action_override(nullptr);
  EXPECT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kOk);
  EXPECT_FALSE(app().action_overridden());
}

// FAPP-052: a flight with substitute action networks names their blobs (CRC-32) in its config
// record (version 2); one without keeps version 1, byte for byte; a record that names some replays
// only with those very blobs set, and says which way it cannot.
TEST_F(FilmAppTest, FAPP052_TheConfigRecordNamesTheSubstituteNetworksFlown) {
  const std::vector<std::uint8_t> good = action_blob(shipped_digest());
  const std::vector<std::uint8_t> whole_shipped = models_blob(shipped_data_digest());
  ActionNetOverride o;
  o.count = 2;
  o.blob[0] = good.data();
  o.size[0] = good.size();
  o.blob[1] = whole_shipped.data();
  o.size[1] = whole_shipped.size();
  app().set_action_override(&o);
  ASSERT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kOk);
  std::vector<std::uint8_t> rec(kMaxFilmConfigBytes);
  rec.resize(app().write_config(rec.data(), rec.size()));
  const std::size_t n_style = valid_config().style_file_size;
  ASSERT_EQ(rec.size(), kFilmConfigHeaderBytes + n_style + 1 + 4 * 2);
  EXPECT_EQ(rec[4] | (rec[5] << 8), kFilmConfigVersionWithOverride);
  static FilmConfig named;  // large: static
  ASSERT_EQ(decode_film_config(rec.data(), rec.size(), named), FilmConfigStatus::kOk);
  EXPECT_EQ(named.action_override_count, 2u);
  EXPECT_EQ(named.action_override_crc[0], rt::crc32(good.data(), good.size()));
  EXPECT_EQ(named.action_override_crc[1], rt::crc32(whole_shipped.data(), whole_shipped.size()));
  // With the same blobs it replays; with them the other way round, one of them, or none, it does not.
  char err[256] = "";
  EXPECT_TRUE(app().configure_for_replay(rec.data(), rec.size(), err, sizeof err)) << err;
  std::swap(o.blob[0], o.blob[1]);
  std::swap(o.size[0], o.size[1]);
  EXPECT_FALSE(app().configure_for_replay(rec.data(), rec.size(), err, sizeof err));
  EXPECT_EQ(app().action_override_status(), ActionOverrideStatus::kNotTheFlown);
  EXPECT_NE(std::string(err).find("not the ones the log was flown with"), std::string::npos) << err;
  o.count = 1;
  EXPECT_FALSE(app().configure_for_replay(rec.data(), rec.size(), err, sizeof err));
  EXPECT_EQ(app().action_override_status(), ActionOverrideStatus::kNotTheFlown);
  app().set_action_override(nullptr);
  EXPECT_FALSE(app().configure_for_replay(rec.data(), rec.size(), err, sizeof err));
  EXPECT_EQ(app().action_override_status(), ActionOverrideStatus::kNotGiven);
  EXPECT_NE(std::string(err).find("flown with substitute action networks"), std::string::npos) << err;
  // The shipped network again: version 1, exactly the plain configuration's encoding.
  ASSERT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kOk);
  std::vector<std::uint8_t> plain(kMaxFilmConfigBytes);
  plain.resize(app().write_config(plain.data(), plain.size()));
  std::vector<std::uint8_t> direct(kMaxFilmConfigBytes);
  std::size_t dn = 0;
  ASSERT_EQ(encode_film_config(valid_config(), direct.data(), direct.size(), dn), FilmConfigStatus::kOk);
  direct.resize(dn);
  EXPECT_EQ(plain, direct);
  EXPECT_EQ(plain[4] | (plain[5] << 8), kFilmConfigVersion);
  // Damaged version-2 records: a count of 0 or over kMaxSegments, or bytes missing or extra.
  std::vector<std::uint8_t> bad = rec;
  bad[kFilmConfigHeaderBytes + n_style] = 0;
  EXPECT_EQ(decode_film_config(bad.data(), bad.size(), named), FilmConfigStatus::kBadValue);
  bad[kFilmConfigHeaderBytes + n_style] = static_cast<std::uint8_t>(kMaxSegments + 1);
  EXPECT_EQ(decode_film_config(bad.data(), bad.size(), named), FilmConfigStatus::kBadValue);
  EXPECT_EQ(decode_film_config(rec.data(), rec.size() - 1, named), FilmConfigStatus::kTooShort);
  EXPECT_EQ(decode_film_config(rec.data(), kFilmConfigHeaderBytes + n_style, named), FilmConfigStatus::kTooShort);
  bad = rec;
  bad.push_back(0);
  EXPECT_EQ(decode_film_config(bad.data(), bad.size(), named), FilmConfigStatus::kTooShort);
  // A configuration may not name more networks than there are segments of a style file.
  static FilmConfig too_many;
  too_many = valid_config();
  too_many.action_override_count = kMaxSegments + 1;
  EXPECT_EQ(validate(too_many), FilmConfigStatus::kBadValue);
}

TEST_F(FilmAppTest, FAPP051_OtherModelsFlyInPlaceOfTheShippedOnesAndBadOnesAreRefused) {
  const std::uint64_t other_digest = shipped_data_digest() ^ 0x5A5A;
  const std::vector<std::uint8_t> other = models_blob(other_digest);
  const std::uint64_t other_style_digest = style_digest_of_shipped_networks(other_digest);
  static FilmConfig made_for_other;  // large: static
  ASSERT_TRUE(testing::make_config(made_for_other, other_style_digest));
  made_for_other.inject_task = 0xFFFFFFFFu;
  made_for_other.inject_every = 0;
  ModelsOverride m{other.data(), other.size()};
  app().set_models_override(&m);
  // A style file of the shipped models does not fly with other models; one made with them does.
  EXPECT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kStyleMismatch);
  ASSERT_EQ(app().configure(made_for_other, FilmDevices{}), FilmAppStatus::kOk);
  EXPECT_TRUE(app().models_overridden());
  EXPECT_EQ(app().style().model_digest, other_style_digest);
  // Substitute action networks must be made for the models flown, not the shipped ones.
  const std::vector<std::uint8_t> shipped_action = action_blob(shipped_digest());
  const std::vector<std::uint8_t> other_action = action_blob(other_style_digest);
  ActionNetOverride o;
  o.blob[0] = shipped_action.data();
  o.size[0] = shipped_action.size();
  o.count = 1;
  app().set_action_override(&o);
  EXPECT_EQ(app().configure(made_for_other, FilmDevices{}), FilmAppStatus::kActionOverrideRefused);
  EXPECT_EQ(app().action_override_status(), ActionOverrideStatus::kOtherModels);
  o.blob[0] = other_action.data();
  o.size[0] = other_action.size();
  EXPECT_EQ(app().configure(made_for_other, FilmDevices{}), FilmAppStatus::kOk);
  app().set_action_override(nullptr);
  // The replay configuration flies them too, and without them the log does not replay.
  std::vector<std::uint8_t> rec(kMaxFilmConfigBytes);
  std::size_t n = 0;
  ASSERT_EQ(encode_film_config(made_for_other, rec.data(), rec.size(), n), FilmConfigStatus::kOk);
  char err[256] = "";
  EXPECT_TRUE(app().configure_for_replay(rec.data(), n, err, sizeof err)) << err;
  app().set_models_override(nullptr);
  EXPECT_FALSE(app().configure_for_replay(rec.data(), n, err, sizeof err));
  EXPECT_NE(std::string(err).find("model digest differs"), std::string::npos) << err;
  // Bad blobs are refused with the reader's reason, never flown.
  std::vector<std::uint8_t> damaged = other;
  damaged[damaged.size() / 2] ^= 0x40;
  const std::vector<std::uint8_t> garbage(300, 0x5A);
  const std::vector<std::uint8_t> bad_layer = models_blob(other_digest, true);
  const auto refused = [&](const std::uint8_t* blob, std::size_t size, models::blob::BlobStatus want, const char* what) {
    ModelsOverride bad{blob, size};
    app().set_models_override(&bad);
    EXPECT_EQ(app().configure(made_for_other, FilmDevices{}), FilmAppStatus::kModelsRefused) << what;
    EXPECT_EQ(app().models_blob_status(), want) << what << ": " << models::blob::to_string(app().models_blob_status());
    app().set_models_override(nullptr);
  };
  refused(garbage.data(), garbage.size(), models::blob::BlobStatus::kBadMagic, "garbage");
  refused(damaged.data(), damaged.size(), models::blob::BlobStatus::kBadCrc, "damaged");
  refused(other.data(), other.size() - 1, models::blob::BlobStatus::kSizeMismatch, "truncated");
  refused(nullptr, 0, models::blob::BlobStatus::kTooSmall, "null");
  refused(bad_layer.data(), bad_layer.size(), models::blob::BlobStatus::kOk, "weight -128 (the layer is refused)");
  EXPECT_GT(std::strlen(to_string(FilmAppStatus::kModelsRefused)), 20u);
  // A set trained on the same data with another style network names the same data digest, but a
  // style file of the shipped networks does not fly with it (NETS-031).
  const std::vector<std::uint8_t> same_data = shipped_as_blob(shipped_data_digest(), true, false, true);
  ModelsOverride sibling{same_data.data(), same_data.size()};
  app().set_models_override(&sibling);
  EXPECT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kStyleMismatch);
  // Nor do substitute action networks made for the shipped networks, with a style file made for the
  // sibling: they were trained on the shipped style network's features.
  static FilmConfig made_for_sibling;  // large: static
  ASSERT_TRUE(testing::make_config(made_for_sibling, sibling_style_digest()));
  made_for_sibling.inject_task = 0xFFFFFFFFu;
  made_for_sibling.inject_every = 0;
  ASSERT_EQ(app().configure(made_for_sibling, FilmDevices{}), FilmAppStatus::kOk);
  o.blob[0] = shipped_action.data();
  o.size[0] = shipped_action.size();
  app().set_action_override(&o);
  EXPECT_EQ(app().configure(made_for_sibling, FilmDevices{}), FilmAppStatus::kActionOverrideRefused);
  EXPECT_EQ(app().action_override_status(), ActionOverrideStatus::kOtherModels);
  const std::vector<std::uint8_t> sibling_action = action_blob(sibling_style_digest());
  o.blob[0] = sibling_action.data();
  o.size[0] = sibling_action.size();
  EXPECT_EQ(app().configure(made_for_sibling, FilmDevices{}), FilmAppStatus::kOk);
  app().set_action_override(nullptr);
  app().set_models_override(nullptr);
  // nullptr flies the shipped models again.
  EXPECT_EQ(app().configure(valid_config(), FilmDevices{}), FilmAppStatus::kOk);
  EXPECT_FALSE(app().models_overridden());
}

}  // namespace
}  // namespace imitfilm::film::app
