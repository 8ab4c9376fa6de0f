#include "tools/imitation/model_set.hpp"

#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "models/nets/int_networks.hpp"
#include "models/nets/quant_blob.hpp"
#include "models/weights/shipped.hpp"
#include "tools/common/file_bytes.hpp"

namespace imitfilm::imitation {

namespace {
ModelSet g_models;
film::app::ModelsOverride g_override;
}  // namespace

void use_models_from(const std::string& dir) {
  if (dir.empty()) throw std::runtime_error("--models wants the folder `imitfilm train --out DIR` wrote");
  const std::string path = dir + "/quant.imfb";
  std::vector<std::uint8_t> bytes;
  errno = 0;
  if (!tools::read_file_bytes(path, bytes)) {
    throw std::runtime_error("cannot read the models '" + path + "': " + (errno != 0 ? std::strerror(errno) : "read error") +
                             " (give the folder `imitfilm train --out DIR` wrote)");
  }
  // Checked as the flight will check it, before anything changes: the blob and every layer.
  auto q = std::make_unique<models::nets::QuantModels>();
  auto nets = std::make_unique<models::nets::IntNetworks>();
  models::blob::BlobHeader header;
  const models::blob::BlobStatus st = models::nets::read_quant_blob(bytes.data(), bytes.size(), *q, &header);
  if (st != models::blob::BlobStatus::kOk) {
    throw std::runtime_error("'" + path + "' is not a usable quantised model blob: " + models::blob::to_string(st) +
                             " (make it again with `imitfilm train`)");
  }
  if (nets->configure(*q) != models::nets::IntStatus::kOk) {
    throw std::runtime_error("the integer runtime refuses the networks in '" + path + "' (make them again with `imitfilm train`)");
  }
  const std::uint32_t next = g_models.generation + 1;
  g_models = ModelSet{dir, std::move(bytes), header.data_digest, next};
  g_override = film::app::ModelsOverride{g_models.quant.data(), g_models.quant.size()};
}

void use_shipped_models() {
  const std::uint32_t next = g_models.generation + 1;
  g_models = ModelSet{};
  g_models.generation = next;
  g_override = {};
}

const ModelSet& models_in_use() { return g_models; }

const film::app::ModelsOverride* models_override() { return g_models.quant.empty() ? nullptr : &g_override; }

std::uint64_t models_data_digest() {
  if (!g_models.quant.empty()) return g_models.data_digest;
  static std::uint64_t shipped = 0;
  if (shipped == 0) {
    auto q = std::make_unique<models::nets::QuantModels>();
    models::blob::BlobHeader header;
    if (models::weights::load_shipped(*q, &header) == models::blob::BlobStatus::kOk) shipped = header.data_digest;
  }
  return shipped;
}

std::string float_models_path() { return g_models.dir.empty() ? std::string() : g_models.dir + "/float.imfb"; }

std::string models_description() { return g_models.dir.empty() ? "the shipped models" : "the models in " + g_models.dir; }

bool choose_models(const char* dir_or_null, std::string& error) {
  if (dir_or_null == nullptr) return true;
  try {
    use_models_from(dir_or_null);
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  return true;
}

}  // namespace imitfilm::imitation
