#include "models/nets/quant_blob.hpp"

#include <cstring>

namespace imitfilm::models::nets {

namespace {
blob::DType to_dtype(QType t) {
  switch (t) {
    case QType::kI8: return blob::DType::kI8;
    case QType::kI32: return blob::DType::kI32;
    case QType::kF32: return blob::DType::kF32;
  }
  return blob::DType::kF32;
}
struct Counter {
  std::uint32_t n = 0;
  std::size_t bytes = 0;
  void operator()(const char*, QType t, void*, std::uint32_t d0, std::uint32_t d1) {
    ++n;
    bytes += static_cast<std::size_t>(d0) * d1 * blob::dtype_size(to_dtype(t));
  }
};
QuantModels& shape_only() {
  static QuantModels m;  // only the shapes are used
  return m;
}
Counter count_all() {
  Counter c;
  for_each_tensor(shape_only(), c);
  return c;
}
Counter count_action() {
  Counter c;
  for_each_action_tensor(shape_only(), c);
  return c;
}
template <class Visit>
blob::BlobStatus read_tensors(const std::uint8_t* data, std::size_t size, QuantModels& m, blob::BlobHeader* header,
                              Visit visit) {
  blob::BlobReader r;
  blob::BlobStatus st = r.open(data, size);
  if (st != blob::BlobStatus::kOk) return st;
  if (r.header().kind != blob::BlobKind::kQuantized) return blob::BlobStatus::kWrongKind;
  // Pass 0 checks every tensor, pass 1 copies: nothing is copied from a blob that is refused.
  for (int pass = 0; pass < 2 && st == blob::BlobStatus::kOk; ++pass) {
    visit(m, [&](const char* name, QType t, void* dst, std::uint32_t d0, std::uint32_t d1) {
      if (st != blob::BlobStatus::kOk) return;
      const void* src = nullptr;
      st = r.find(name, to_dtype(t), d0, d1, src);
      if (st == blob::BlobStatus::kOk && pass == 1) {
        std::memcpy(dst, src, static_cast<std::size_t>(d0) * d1 * blob::dtype_size(to_dtype(t)));
      }
    });
  }
  if (st == blob::BlobStatus::kOk && header != nullptr) *header = r.header();
  return st;
}
}  // namespace

std::size_t quant_blob_capacity() {
  const Counter c = count_all();
  return blob::blob_capacity(c.n, c.bytes);
}

blob::BlobStatus write_quant_blob(QuantModels& m, std::uint64_t data_digest, std::uint64_t seed, std::uint8_t* buffer,
                                  std::size_t capacity, std::size_t& size) {
  blob::BlobWriter w(buffer, capacity, count_all().n, blob::BlobKind::kQuantized, data_digest, seed);
  for_each_tensor(m, [&](const char* name, QType t, void* data, std::uint32_t d0, std::uint32_t d1) {
    w.add(name, to_dtype(t), d0, d1, data);
  });
  return w.finish(size);
}

blob::BlobStatus read_quant_blob(const std::uint8_t* data, std::size_t size, QuantModels& m, blob::BlobHeader* header) {
  return read_tensors(data, size, m, header, [](QuantModels& q, auto&& f) { for_each_tensor(q, f); });
}

std::size_t quant_action_blob_capacity() {
  const Counter c = count_action();
  return blob::blob_capacity(c.n, c.bytes);
}

blob::BlobStatus write_quant_action_blob(QuantModels& m, std::uint64_t models_digest, std::uint64_t seed,
                                         std::uint8_t* buffer, std::size_t capacity, std::size_t& size) {
  blob::BlobWriter w(buffer, capacity, count_action().n, blob::BlobKind::kQuantized, models_digest, seed);
  for_each_action_tensor(m, [&](const char* name, QType t, void* data, std::uint32_t d0, std::uint32_t d1) {
    w.add(name, to_dtype(t), d0, d1, data);
  });
  return w.finish(size);
}

blob::BlobStatus read_quant_action_blob(const std::uint8_t* data, std::size_t size, QuantModels& m,
                                        blob::BlobHeader* header) {
  return read_tensors(data, size, m, header, [](QuantModels& q, auto&& f) { for_each_action_tensor(q, f); });
}

namespace {
// FNV-1a, 64 bit, over a tensor visitor's names and bytes.
struct Fnv64 {
  std::uint64_t h = 14695981039346656037ull;
  void add(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;  // bounded: the tensor's bytes
  }
  void operator()(const char* name, QType t, void* data, std::uint32_t d0, std::uint32_t d1) {
    add(name, std::strlen(name));
    add(data, static_cast<std::size_t>(d0) * d1 * blob::dtype_size(to_dtype(t)));
  }
};
}  // namespace

std::uint64_t style_models_digest(const QuantModels& m, std::uint64_t data_digest) {
  QuantModels& q = const_cast<QuantModels&>(m);  // the visitors take a mutable model; this one only reads
  Fnv64 f;
  f.add(&data_digest, sizeof data_digest);
  for_each_style_tensor(q, f);
  return f.h;
}

}  // namespace imitfilm::models::nets
