#pragma once
// Versioned model blob (models/blob/README.md, BLOB-001..BLOB-008). Little-endian, 16-byte aligned
// tensors. Flight core: no exceptions, no heap; the reader works in place on caller memory (a file
// read on the host, or the constant array the generator emits for the flight binary).
//
//   header (48 bytes)
//     0  char[4]  magic "IFMB"
//     4  u16      format version (kBlobVersion)
//     6  u16      model kind (BlobKind)
//     8  u32      tensor count
//    12  u32      total bytes (header + table + data)
//    16  u64      training-data digest (FNV-1a of the features the models were trained on)
//    24  u64      seed the models were trained with
//    32  u32      reserved (0)
//    36  u32      reserved (0)
//    40  u32      reserved (0)
//    44  u32      CRC-32 (IEEE 802.3, zlib's) of bytes [0, 44) and [48, total)
//   table: tensor count x 48-byte entries
//     0  char[24] name, NUL padded (at least one NUL)
//    24  u8       dtype (DType)
//    25  u8       rank (1 or 2)
//    26  u16      reserved (0)
//    28  u32      dim0
//    32  u32      dim1 (1 for rank 1)
//    36  u32      byte offset of the data from the blob start (16-byte aligned)
//    40  u32      byte size (= dim0 * dim1 * element size)
//    44  u32      reserved (0)
//   data

#include <cstddef>
#include <cstdint>

namespace imitfilm::models::blob {

constexpr std::uint8_t kMagic[4] = {'I', 'F', 'M', 'B'};
// 2: the action network is residual (MLP 2 outputs a_{t+1} - a_t); a version-1 blob's MLP 2 gave
//    a_{t+1} itself and would be misread, so it is refused.
constexpr std::uint16_t kBlobVersion = 2;
constexpr std::size_t kHeaderBytes = 48;
constexpr std::size_t kEntryBytes = 48;
constexpr std::size_t kNameBytes = 24;
constexpr std::size_t kDataAlign = 16;
constexpr std::uint32_t kMaxTensors = 256;
constexpr std::uint32_t kMaxBlobBytes = 64u << 20;

enum class BlobKind : std::uint16_t { kFloat = 1, kQuantized = 2 };
enum class DType : std::uint8_t { kF32 = 1, kI8 = 2, kI32 = 3 };
std::size_t dtype_size(DType t);

enum class BlobStatus : std::uint8_t {
  kOk,
  kTooSmall,        // fewer bytes than a header
  kBadMagic,        // not a model blob
  kUnknownVersion,  // a format version this build does not read
  kSizeMismatch,    // the header's total differs from the bytes given
  kBadCrc,          // contents changed after writing (or truncated inside)
  kBadTable,        // a table entry points outside the blob, is misaligned, has a bad dtype/rank/name
  kWrongKind,       // float blob where a quantized one is needed, or the reverse
  kMissingTensor,   // a tensor the runtime needs is not in the blob
  kShapeMismatch,   // a tensor's dtype or dimensions do not fit the runtime's network
  kBufferTooSmall,  // writer: the caller's buffer cannot hold the blob
  kTooManyTensors,  // writer: more than kMaxTensors
  kBadName,         // writer: empty name or longer than 23 characters
};
const char* to_string(BlobStatus s);

// CRC-32 (reflected 0xEDB88320, init 0xFFFFFFFF, final xor 0xFFFFFFFF): crc32("123456789") = 0xCBF43926.
std::uint32_t crc32(const std::uint8_t* data, std::size_t n, std::uint32_t crc = 0);

struct TensorInfo {
  char name[kNameBytes];
  DType dtype;
  std::uint8_t rank;
  std::uint32_t dim0;
  std::uint32_t dim1;
  std::uint32_t offset;
  std::uint32_t bytes;
};

struct BlobHeader {
  std::uint16_t version = 0;
  BlobKind kind = BlobKind::kFloat;
  std::uint32_t tensor_count = 0;
  std::uint32_t total_bytes = 0;
  std::uint64_t data_digest = 0;
  std::uint64_t seed = 0;
};

// Reads a blob in place. open() checks magic, version, size, CRC and every table entry before
// anything else may be read.
class BlobReader {
 public:
  BlobStatus open(const std::uint8_t* data, std::size_t size);
  const BlobHeader& header() const { return hdr_; }
  std::uint32_t tensor_count() const { return hdr_.tensor_count; }
  TensorInfo tensor(std::uint32_t i) const;  // i < tensor_count()

  // Finds `name` and checks it has exactly this dtype and shape (rank 1: dim1 = 1).
  BlobStatus find(const char* name, DType dtype, std::uint32_t dim0, std::uint32_t dim1, const void*& data) const;

 private:
  const std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
  BlobHeader hdr_{};
  bool ok_ = false;
};

// Writes a blob into a caller buffer: begin(), add() each tensor, finish() (computes the CRC).
class BlobWriter {
 public:
  BlobWriter(std::uint8_t* buffer, std::size_t capacity, std::uint32_t tensor_count, BlobKind kind,
             std::uint64_t data_digest, std::uint64_t seed);
  BlobStatus add(const char* name, DType dtype, std::uint32_t dim0, std::uint32_t dim1, const void* data);
  // Returns the final size in `size`; every declared tensor must have been added.
  BlobStatus finish(std::size_t& size);
  BlobStatus status() const { return status_; }

 private:
  std::uint8_t* buf_;
  std::size_t cap_;
  std::uint32_t count_;
  std::uint32_t added_ = 0;
  std::size_t data_end_;
  BlobStatus status_ = BlobStatus::kOk;
};

// Bytes needed for a blob with `count` tensors whose data sizes sum to at most `data_bytes`
// (including alignment padding).
constexpr std::size_t blob_capacity(std::uint32_t count, std::size_t data_bytes) {
  return kHeaderBytes + kEntryBytes * count + data_bytes + kDataAlign * (count + 1);
}

}  // namespace imitfilm::models::blob
