// models/blob and the blob forms of models/nets (BLOB-001..BLOB-008, NETS-001, NETS-010).

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "models/blob/blob.hpp"
#include "models/nets/float_blob.hpp"
#include "models/nets/quant_blob.hpp"

namespace {

using namespace imitfilm::models;
using blob::BlobStatus;

std::unique_ptr<nets::FloatModels> random_models(std::uint32_t seed) {
  auto m = std::make_unique<nets::FloatModels>();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  nets::for_each_tensor(*m, [&](const char*, float* d, std::uint32_t d0, std::uint32_t d1) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(d0) * d1; ++i) d[i] = u(rng);
  });
  return m;
}

std::vector<std::uint8_t> float_blob(nets::FloatModels& m) {
  std::vector<std::uint8_t> b(nets::float_blob_capacity());
  std::size_t n = 0;
  EXPECT_EQ(nets::write_float_blob(m, 0x1234abcdULL, 7, b.data(), b.size(), n), BlobStatus::kOk);
  b.resize(n);
  return b;
}

// Recomputes the CRC after a deliberate edit, so that the check after the CRC is what refuses it.
void fix_crc(std::vector<std::uint8_t>& b) {
  std::uint32_t c = blob::crc32(b.data(), 44);
  c = blob::crc32(b.data() + blob::kHeaderBytes, b.size() - blob::kHeaderBytes, c);
  for (int k = 0; k < 4; ++k) b[44 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(c >> (8 * k));
}

TEST(ModelsBlob, Crc32CheckValue) {  // BLOB-001
  const char* s = "123456789";
  EXPECT_EQ(blob::crc32(reinterpret_cast<const std::uint8_t*>(s), 9), 0xCBF43926u);
}

TEST(ModelsBlob, FloatRoundTripIsExact) {  // BLOB-002, NETS-001
  auto m = random_models(1);
  auto b = float_blob(*m);
  auto r = std::make_unique<nets::FloatModels>();
  blob::BlobHeader h{};
  ASSERT_EQ(nets::read_float_blob(b.data(), b.size(), *r, &h), BlobStatus::kOk);
  EXPECT_EQ(h.version, blob::kBlobVersion);
  EXPECT_EQ(h.data_digest, 0x1234abcdULL);
  EXPECT_EQ(h.seed, 7u);
  EXPECT_EQ(std::memcmp(m.get(), r.get(), sizeof(nets::FloatModels)), 0);
  EXPECT_EQ(nets::float_tensor_count(), 60u);  // 8 LSTMs x 4, 2 attentions x 2, 4 classifiers x 2, 2 x 4 action layers x 2
}

TEST(ModelsBlob, BadCrcRefusedAndModelsUntouched) {  // BLOB-003
  auto m = random_models(2);
  auto b = float_blob(*m);
  b[b.size() / 2] ^= 0x01;  // one bit in the weights
  auto r = random_models(3);
  auto before = std::make_unique<nets::FloatModels>(*r);
  EXPECT_EQ(nets::read_float_blob(b.data(), b.size(), *r), BlobStatus::kBadCrc);
  EXPECT_EQ(std::memcmp(before.get(), r.get(), sizeof(nets::FloatModels)), 0);
  EXPECT_STRNE(blob::to_string(BlobStatus::kBadCrc), "ok");
}

TEST(ModelsBlob, UnknownVersionRefused) {  // BLOB-004
  auto m = random_models(4);
  auto b = float_blob(*m);
  b[4] = 1;  // version 1: the action network of that format was not residual
  fix_crc(b);
  auto r = std::make_unique<nets::FloatModels>();
  EXPECT_EQ(nets::read_float_blob(b.data(), b.size(), *r), BlobStatus::kUnknownVersion);
}

TEST(ModelsBlob, MagicSizeAndTruncationRefused) {  // BLOB-005
  auto m = random_models(5);
  auto b = float_blob(*m);
  auto r = std::make_unique<nets::FloatModels>();
  EXPECT_EQ(nets::read_float_blob(b.data(), 20, *r), BlobStatus::kTooSmall);
  EXPECT_EQ(nets::read_float_blob(b.data(), b.size() - 16, *r), BlobStatus::kSizeMismatch);
  auto c = b;
  c[0] = 'X';
  EXPECT_EQ(nets::read_float_blob(c.data(), c.size(), *r), BlobStatus::kBadMagic);
  // A table entry pointing past the end, with a valid CRC.
  auto d = b;
  d[blob::kHeaderBytes + 36 + 2] = 0xff;
  fix_crc(d);
  EXPECT_EQ(nets::read_float_blob(d.data(), d.size(), *r), BlobStatus::kBadTable);
}

TEST(ModelsBlob, ShapesThatDoNotFitRefused) {  // BLOB-006
  // A blob whose first tensor (fg_enc.w_ih, 128 x 6) says 128 x 5: valid file, wrong network.
  auto m = random_models(6);
  auto b = float_blob(*m);
  std::uint8_t* e = b.data() + blob::kHeaderBytes;
  ASSERT_STREQ(reinterpret_cast<const char*>(e), "fg_enc.w_ih");
  e[32] = 5;                 // dim1
  e[40] = static_cast<std::uint8_t>(128 * 5 * 4 & 0xff);  // bytes = 2560 = 0x0A00
  e[41] = static_cast<std::uint8_t>((128 * 5 * 4) >> 8);
  fix_crc(b);
  auto r = std::make_unique<nets::FloatModels>();
  EXPECT_EQ(nets::read_float_blob(b.data(), b.size(), *r), BlobStatus::kShapeMismatch);
  // A renamed tensor: the runtime's one is missing.
  auto c = float_blob(*m);
  c[blob::kHeaderBytes] = 'x';
  fix_crc(c);
  EXPECT_EQ(nets::read_float_blob(c.data(), c.size(), *r), BlobStatus::kMissingTensor);
}

TEST(ModelsBlob, KindsAreNotInterchangeable) {  // BLOB-007
  auto m = random_models(7);
  auto b = float_blob(*m);
  auto q = std::make_unique<nets::QuantModels>();
  EXPECT_EQ(nets::read_quant_blob(b.data(), b.size(), *q), BlobStatus::kWrongKind);
  std::vector<std::uint8_t> qb(nets::quant_blob_capacity());
  std::size_t n = 0;
  q->io[0] = 0.5f;
  q->fg_enc.wx[3] = -7;
  ASSERT_EQ(nets::write_quant_blob(*q, 1, 2, qb.data(), qb.size(), n), BlobStatus::kOk);
  auto q2 = std::make_unique<nets::QuantModels>();
  ASSERT_EQ(nets::read_quant_blob(qb.data(), n, *q2), BlobStatus::kOk);
  EXPECT_EQ(q2->fg_enc.wx[3], -7);
  EXPECT_EQ(q2->io[0], 0.5f);
  EXPECT_EQ(nets::read_float_blob(qb.data(), n, *m), BlobStatus::kWrongKind);
}

TEST(ModelsBlob, WriterRefusesBadInput) {  // BLOB-008
  std::vector<std::uint8_t> buf(4096);
  const float x[4] = {1, 2, 3, 4};
  blob::BlobWriter w(buf.data(), buf.size(), 2, blob::BlobKind::kFloat, 0, 0);
  EXPECT_EQ(w.add("a_name_that_is_far_too_long_for_it", blob::DType::kF32, 4, 1, x), BlobStatus::kBadName);
  blob::BlobWriter w2(buf.data(), 100, 2, blob::BlobKind::kFloat, 0, 0);
  EXPECT_EQ(w2.add("x", blob::DType::kF32, 4, 1, x), BlobStatus::kBufferTooSmall);
  blob::BlobWriter w3(buf.data(), buf.size(), 2, blob::BlobKind::kFloat, 0, 0);
  EXPECT_EQ(w3.add("x", blob::DType::kF32, 4, 1, x), BlobStatus::kOk);
  std::size_t n = 0;
  EXPECT_EQ(w3.finish(n), BlobStatus::kMissingTensor);  // declared 2, added 1
}

}  // namespace
