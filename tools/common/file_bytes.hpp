#pragma once
// A whole file as bytes, for the host code that reads model blobs (eval, replay, train, --models).

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace imitfilm::tools {

// False when the file cannot be opened (errno says why) or a read fails; `out` then holds what was
// read before the failure.
inline bool read_file_bytes(const std::string& path, std::vector<std::uint8_t>& out) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  out.clear();
  unsigned char buf[65536];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) out.insert(out.end(), buf, buf + n);  // bounded: file size
  const bool ok = std::ferror(f) == 0;
  std::fclose(f);
  return ok;
}

}  // namespace imitfilm::tools
