// imitfilm train: trains every model of DESIGN.md section 5 (and the paper's baselines) on a
// simulated dataset, quantises the shipped ones, writes the model blobs. See models/trainer/README.md.

// The usage line, the same with or without the trainer in the build.
constexpr const char* kTrainUsage = "--data DIR --out DIR [--seed N] [--tiny] [--actions-from DIR] [--json]";

#if !defined(IMITFILM_HAVE_TRAINER)
// This build has no libtorch trainer (IMITFILM_TRAINER=OFF or libtorch missing): the command says so.
#include <cstring>

#include "tools/common/command.hpp"
namespace {
int run(int argc, char** argv) {
  // --help still answers (DESIGN.md section 11: every command takes it), and says what is missing.
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0) {
      imitfilm::cli::print_help("imitfilm train", kTrainUsage,
                                "Trains the models (models/trainer/README.md). This build has no trainer: install\n"
                                "libtorch-dev and configure with -DIMITFILM_TRAINER=ON.",
                                nullptr, 0);
      return imitfilm::cli::kExitOk;
    }
  }
  return imitfilm::cli::fail(imitfilm::cli::kExitUsage, "imitfilm train",
                             "this build has no trainer: install libtorch-dev and configure with -DIMITFILM_TRAINER=ON");
}
}  // namespace
IMITFILM_COMMAND("train", "train the style, action and baseline networks (not in this build)", run);
#else

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <vector>

#include "models/features/extract.hpp"
#include "models/nets/float_blob.hpp"
#include "models/trainer/calibrate.hpp"
#include "models/trainer/trainer.hpp"
#include "tools/common/command.hpp"
#include "tools/common/file_bytes.hpp"

namespace {

using namespace imitfilm;
namespace fs = std::filesystem;

constexpr const char* kName = "imitfilm train";

const cli::OptionSpec kSpecs[] = {
    {"data", cli::OptionKind::kValue, "dataset folder written by `imitfilm dataset` (its train split is used)"},
    {"out", cli::OptionKind::kValue, "output folder for float.imfb, quant.imfb and train_report.json"},
    {"seed", cli::OptionKind::kValue, "training seed (default 1)"},
    {"tiny", cli::OptionKind::kFlag, "a few epochs only (smoke test; not for shipping)"},
    {"threads", cli::OptionKind::kValue, "CPU threads for libtorch and feature extraction, 1-2 (default 2)"},
    {"ae-epochs", cli::OptionKind::kValue, "autoencoder epochs (default: see models/trainer/README.md)"},
    {"style-epochs", cli::OptionKind::kValue, "style network epochs, for FG+BG+Att and each baseline"},
    {"action-epochs", cli::OptionKind::kValue, "action network epochs, for each loss"},
    {"style-crops", cli::OptionKind::kValue, "sequences (random crops) per video and epoch for the style networks, 1-16"},
    {"style-switch", cli::OptionKind::kValue, "share of style sequences that start with a stretch of another style, 0-1"},
    {"action-s-weight", cli::OptionKind::kValue, "weight of the on-screen height s in the action loss, 0.1-100 (default 1)"},
    {"action-noise", cli::OptionKind::kValue, "noise on the current action in action training, share of its spread, 0-1"},
    {"rollout-rounds", cli::OptionKind::kValue, "Data-as-Demonstrator rounds of the action networks, 0-10 (default 0: teacher forcing only, the paper's)"},
    {"rollout-epochs", cli::OptionKind::kValue, "action epochs after each rollout round, 1-1000 (default 8)"},
    {"actions-from", cli::OptionKind::kValue, "folder with a float.imfb trained on the same data: keep its encoders and style networks, train only the action networks"},
};

bool write_bytes(const std::string& path, const std::vector<std::uint8_t>& b, std::size_t n) {
  const std::string tmp = path + ".part";
  {
    std::ofstream o(tmp, std::ios::binary);
    o.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(n));
    if (!o) return false;
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  return !ec;
}

int run(int argc, char** argv) {
  cli::Args args;
  if (!args.parse(argc, argv, 1, kSpecs, sizeof kSpecs / sizeof kSpecs[0])) {
    return cli::fail(cli::kExitUsage, kName, "%s (see --help)", args.error());
  }
  if (args.help()) {
    cli::print_help(kName, kTrainUsage,
                    "Extracts features (KLT motion field on the rendered frames, ground-truth boxes), trains the\n"
                    "two snippet autoencoders, the style network FG+BG+Att and the baselines FG-only, BG-only,\n"
                    "FG+BG, the action network with the proposed loss and with Duan et al.'s loss (Adamax, lr\n"
                    "0.001), quantises the shipped networks with a calibration set and writes OUT/float.imfb,\n"
                    "OUT/quant.imfb and OUT/train_report.json.",
                    kSpecs, sizeof kSpecs / sizeof kSpecs[0]);
    return cli::kExitOk;
  }
  const char* data = args.value("data");
  const char* out = args.value("out");
  if (data == nullptr || out == nullptr) return cli::fail(cli::kExitUsage, kName, "--data DIR and --out DIR are required");
  long long seed = 1, threads = 2;
  if (!args.get_int("seed", seed) || !args.get_int("threads", threads)) return cli::fail(cli::kExitUsage, kName, "%s", args.error());
  if (seed < 0) return cli::fail(cli::kExitUsage, kName, "--seed must be >= 0, got %lld", seed);
  if (threads < 1 || threads > 2) return cli::fail(cli::kExitUsage, kName, "--threads must be 1 or 2, got %lld", threads);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return cli::fail(cli::kExitIo, kName, "cannot create %s: %s", out, ec.message().c_str());

  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto t0 = std::chrono::steady_clock::now();
  models::features::DatasetFeatures ds;
  try {
    models::features::LoadOptions lo;
    lo.threads = static_cast<int>(threads);
    lo.progress = [tty](int done, int total) {
      if (tty) std::fprintf(stderr, "\rfeatures: %d/%d clips", done, total);
      if (tty && done == total) std::fprintf(stderr, "\n");
    };
    ds = models::features::load_dataset(data, lo);
  } catch (const std::exception& e) {
    return cli::fail(cli::kExitUsage, kName, "%s", e.what());
  }
  std::vector<models::features::ClipFeatures> train;
  for (const auto& c : ds.clips)
    if (c.train) train.push_back(c);
  if (train.empty()) return cli::fail(cli::kExitUsage, kName, "%s has no training clips (names NNNN_train_STYLE)", data);
  std::fprintf(stderr, "features: %zu clips (%zu train), %d from cache, %.1f s, digest %016llx\n", ds.clips.size(),
               train.size(), ds.cached, ds.extract_s, static_cast<unsigned long long>(ds.digest));

  models::trainer::TrainConfig cfg = args.has("tiny") ? models::trainer::tiny_config(static_cast<std::uint64_t>(seed))
                                                      : models::trainer::TrainConfig{};
  cfg.seed = static_cast<std::uint64_t>(seed);
  cfg.threads = static_cast<int>(threads);
  {
    long long ae = cfg.ae_epochs, st = cfg.style_epochs, ac = cfg.action_epochs;
    if (!args.get_int("ae-epochs", ae) || !args.get_int("style-epochs", st) || !args.get_int("action-epochs", ac)) {
      return cli::fail(cli::kExitUsage, kName, "%s", args.error());
    }
    if (ae < 1 || st < 1 || ac < 1 || ae > 10000 || st > 10000 || ac > 10000) {
      return cli::fail(cli::kExitUsage, kName, "epochs must be 1-10000");
    }
    cfg.ae_epochs = static_cast<int>(ae);
    cfg.style_epochs = static_cast<int>(st);
    cfg.action_epochs = static_cast<int>(ac);
    long long crops = cfg.style_crops;
    if (!args.get_int("style-crops", crops)) return cli::fail(cli::kExitUsage, kName, "%s", args.error());
    if (crops < 1 || crops > 16) return cli::fail(cli::kExitUsage, kName, "--style-crops must be 1-16, got %lld", crops);
    cfg.style_crops = static_cast<int>(crops);
    double sw = cfg.style_switch_prob;
    if (!args.get_double("style-switch", sw)) return cli::fail(cli::kExitUsage, kName, "%s", args.error());
    if (!(sw >= 0.0 && sw <= 1.0)) return cli::fail(cli::kExitUsage, kName, "--style-switch must be 0-1, got %g", sw);
    cfg.style_switch_prob = static_cast<float>(sw);
    double sweight = cfg.action_s_weight;
    if (!args.get_double("action-s-weight", sweight)) return cli::fail(cli::kExitUsage, kName, "%s", args.error());
    if (!(sweight >= 0.1 && sweight <= 100.0)) {
      return cli::fail(cli::kExitUsage, kName, "--action-s-weight must be 0.1-100, got %g", sweight);
    }
    cfg.action_s_weight = static_cast<float>(sweight);
    double noise = cfg.action_input_noise;
    if (!args.get_double("action-noise", noise)) return cli::fail(cli::kExitUsage, kName, "%s", args.error());
    if (!(noise >= 0.0 && noise <= 1.0)) return cli::fail(cli::kExitUsage, kName, "--action-noise must be 0-1, got %g", noise);
    cfg.action_input_noise = static_cast<float>(noise);
    long long rounds = cfg.action_rollout_rounds, repochs = cfg.action_rollout_epochs;
    if (!args.get_int("rollout-rounds", rounds) || !args.get_int("rollout-epochs", repochs)) {
      return cli::fail(cli::kExitUsage, kName, "%s", args.error());
    }
    if (rounds < 0 || rounds > 10) return cli::fail(cli::kExitUsage, kName, "--rollout-rounds must be 0-10, got %lld", rounds);
    if (repochs < 1 || repochs > 1000) return cli::fail(cli::kExitUsage, kName, "--rollout-epochs must be 1-1000, got %lld", repochs);
    cfg.action_rollout_rounds = static_cast<int>(rounds);
    cfg.action_rollout_epochs = static_cast<int>(repochs);
  }
  // --actions-from: the encoders and style networks of an earlier run on this dataset.
  std::unique_ptr<models::nets::FloatModels> from;
  if (const char* dir = args.value("actions-from"); dir != nullptr) {
    const std::string p = (fs::path(dir) / "float.imfb").string();
    std::vector<std::uint8_t> b;
    if (!tools::read_file_bytes(p, b)) {
      return cli::fail(cli::kExitUsage, kName, "--actions-from: cannot read %s (give the folder an earlier `imitfilm train` wrote)", p.c_str());
    }
    from = std::make_unique<models::nets::FloatModels>();
    models::blob::BlobHeader h{};
    const auto st = models::nets::read_float_blob(b.data(), b.size(), *from, &h);
    if (st != models::blob::BlobStatus::kOk) {
      return cli::fail(cli::kExitUsage, kName, "--actions-from: %s is not a float model blob (%s)", p.c_str(), models::blob::to_string(st));
    }
    if (h.data_digest != ds.digest) {
      return cli::fail(cli::kExitUsage, kName,
                       "--actions-from: %s was trained on other data (digest %016llx, this dataset %016llx): train everything, "
                       "or give the dataset it was trained on",
                       p.c_str(), static_cast<unsigned long long>(h.data_digest), static_cast<unsigned long long>(ds.digest));
    }
  }
  models::trainer::TrainReport rep;
  std::unique_ptr<models::nets::FloatModels> m;
  try {
    const models::trainer::ProgressFn progress = [tty](const std::string& stage, int ep, int total, double loss) {
      if (tty) {
        std::fprintf(stderr, "\r%-18s epoch %4d/%-4d loss %.5f", stage.c_str(), ep, total, loss);
        if (ep == total) std::fprintf(stderr, "\n");
      } else if (ep == total || ep % 20 == 0) {
        std::fprintf(stderr, "%s epoch %d/%d loss %.5f\n", stage.c_str(), ep, total, loss);
      }
    };
    m = from != nullptr ? models::trainer::retrain_actions(train, *from, cfg, rep, progress)
                        : models::trainer::train_all(train, cfg, rep, progress);
  } catch (const std::exception& e) {
    return cli::fail(cli::kExitFailure, kName, "training failed: %s", e.what());
  }

  // Float blob.
  std::vector<std::uint8_t> buf(models::nets::float_blob_capacity());
  std::size_t n = 0;
  auto st = models::nets::write_float_blob(*m, ds.digest, cfg.seed, buf.data(), buf.size(), n);
  if (st != models::blob::BlobStatus::kOk) return cli::fail(cli::kExitFailure, kName, "float blob: %s", models::blob::to_string(st));
  const std::string float_path = (fs::path(out) / "float.imfb").string();
  if (!write_bytes(float_path, buf, n)) return cli::fail(cli::kExitIo, kName, "cannot write %s", float_path.c_str());

  // Post-training quantisation of the shipped nets with a calibration set from the training clips.
  models::trainer::QuantizeSummary qs;
  std::vector<std::uint8_t> qbuf;
  std::size_t qn = 0;
  const std::string quant_path = (fs::path(out) / "quant.imfb").string();
  {
    std::string err;
    if (!models::trainer::quantize_and_write(*m, train, ds.digest, cfg.seed, qbuf, qn, qs, err)) {
      return cli::fail(cli::kExitFailure, kName, "quantisation failed: %s", err.c_str());
    }
    if (!write_bytes(quant_path, qbuf, qn)) return cli::fail(cli::kExitIo, kName, "cannot write %s", quant_path.c_str());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const std::string rep_path = (fs::path(out) / "train_report.json").string();
  std::FILE* f = std::fopen(rep_path.c_str(), "w");
  for (int pass = 0; pass < 2; ++pass) {
    std::FILE* o = pass == 0 ? f : stdout;
    if (o == nullptr || (pass == 1 && !args.json())) continue;
    cli::JsonWriter j(o, true);
    j.begin_object();
    j.field("data", data).field("seed", seed).field("tiny", args.has("tiny"));
    j.field("ae_epochs", cfg.ae_epochs).field("style_epochs", cfg.style_epochs).field("action_epochs", cfg.action_epochs);
    j.field("actions_from", args.value("actions-from") != nullptr ? args.value("actions-from") : "");
    j.field("rollout_rounds", cfg.action_rollout_rounds).field("rollout_epochs", cfg.action_rollout_epochs);
    j.field("style_crops", cfg.style_crops).field("action_noise", cfg.action_input_noise).field("style_switch", cfg.style_switch_prob).field("action_s_weight", cfg.action_s_weight);
    j.key("data_digest").value(static_cast<unsigned long long>(ds.digest));
    j.field("train_clips", static_cast<long long>(train.size())).field("train_videos_with_flips", rep.train_videos);
    j.field("train_snippets_with_flips", rep.train_snippets).field("action_tuples", rep.action_tuples);
    j.field("feature_extract_s", ds.extract_s).field("train_s", rep.wall_s).field("wall_s", wall);
    j.key("stages").begin_array();
    for (const auto& s : rep.stages) {
      j.begin_object().field("stage", s.stage.c_str()).field("epochs", s.epochs).field("final_loss", s.final_loss);
      j.field("wall_s", s.wall_s).end_object();
    }
    j.end_array();
    j.field("float_blob", float_path.c_str()).field("float_blob_bytes", static_cast<long long>(n));
    j.field("quant_blob", quant_path.c_str()).field("quant_blob_bytes", static_cast<long long>(qn));
    j.field("calibration_snippets", qs.calibration_snippets).field("calibration_videos", qs.calibration_videos);
    j.end_object();
    j.finish();
  }
  if (f != nullptr) std::fclose(f);
  std::fprintf(stderr, "train: %.1f s (features %.1f s, training %.1f s); wrote %s, %s\n", wall, ds.extract_s, rep.wall_s,
               float_path.c_str(), quant_path.c_str());
  return cli::kExitOk;
}

}  // namespace

IMITFILM_COMMAND("train", "train the style, action and baseline networks on a simulated dataset", run);

#endif  // IMITFILM_HAVE_TRAINER
