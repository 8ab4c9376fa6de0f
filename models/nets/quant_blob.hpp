#pragma once
// QuantModels <-> model blob (kind kQuantized).

#include <cstddef>
#include <cstdint>

#include "models/blob/blob.hpp"
#include "models/nets/quant_models.hpp"

namespace imitfilm::models::nets {

std::size_t quant_blob_capacity();

blob::BlobStatus write_quant_blob(QuantModels& m, std::uint64_t data_digest, std::uint64_t seed, std::uint8_t* buffer,
                                  std::size_t capacity, std::size_t& size);

// Refuses a bad CRC, an unknown version, the float kind, a missing tensor or one whose shape does
// not fit the runtime networks, before it copies anything (m is unchanged on an error).
blob::BlobStatus read_quant_blob(const std::uint8_t* data, std::size_t size, QuantModels& m,
                                 blob::BlobHeader* header = nullptr);

// The action network alone (NETS-011; film/app's action-network override, models/trainer/scratch):
// a blob of kind kQuantized with only the tensors of for_each_action_tensor. By convention its
// data_digest field names the encoders and style network it works with (their
// style_models_digest, below: what film/app checks), its seed the seed it was trained with.
std::size_t quant_action_blob_capacity();
blob::BlobStatus write_quant_action_blob(QuantModels& m, std::uint64_t models_digest, std::uint64_t seed,
                                         std::uint8_t* buffer, std::size_t capacity, std::size_t& size);
// Copies only the action tensors into m (the others are untouched); refuses like read_quant_blob,
// before it copies anything. A full quantised blob is accepted too (its action network).
blob::BlobStatus read_quant_action_blob(const std::uint8_t* data, std::size_t size, QuantModels& m,
                                        blob::BlobHeader* header = nullptr);

// Names the networks a style feature v comes from (NETS-031): a 64-bit FNV-1a digest of
// `data_digest` and of every tensor of the encoders, the style network and its classifier (not the
// action network's). A style file carries it as its model digest, so a style file is flown only
// with the very encoders and style network that made it: two model sets trained on the same data
// with other settings differ here, and a set whose action network alone was retrained
// (`imitfilm train --actions-from`) does not. Tensor bytes are read in memory order (both targets
// are little-endian), so x86-64 and aarch64 agree.
std::uint64_t style_models_digest(const QuantModels& m, std::uint64_t data_digest);

}  // namespace imitfilm::models::nets
