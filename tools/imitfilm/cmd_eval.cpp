// imitfilm eval: the paper's evaluation on a simulated test split (models/trainer/README.md):
// confusion matrices of the four style baselines (Fig. 7), per-style action MSE of w, v, s for the
// proposed loss and Duan et al.'s (Table 3), float versus quantised agreement, and a Markdown report
// with PNG plots.

#if !defined(IMITFILM_HAVE_TRAINER_DATA)
#include "tools/common/command.hpp"
namespace {
int run(int, char**) {
  return imitfilm::cli::fail(imitfilm::cli::kExitUsage, "imitfilm eval",
                             "this build has no model evaluation (needs the host tools: OpenCV and the simulator)");
}
}  // namespace
IMITFILM_COMMAND("eval", "evaluate the trained models (not in this build)", run);
#else

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "models/features/extract.hpp"
#include "models/nets/float_blob.hpp"
#include "models/nets/int_networks.hpp"
#include "models/nets/quant_blob.hpp"
#include "models/trainer/embed.hpp"
#include "models/trainer/rollout.hpp"
#include "sim/geometry/style.hpp"
#include "tools/common/command.hpp"
#include "tools/common/file_bytes.hpp"

namespace {

using namespace imitfilm;
namespace fs = std::filesystem;
using models::kActionDim;
using models::kBgEmbedding;
using models::kFgEmbedding;
using models::kStyleClasses;
using models::kStyleFeature;

constexpr const char* kName = "imitfilm eval";
constexpr int kS = 5;
// Table 3's row order (the paper's): fly-by, fly-through, orbiting, follow, super-dolly.
constexpr int kTableOrder[kS] = {0, 1, 3, 2, 4};

const cli::OptionSpec kSpecs[] = {
    {"data", cli::OptionKind::kValue, "dataset folder (its test split is evaluated)"},
    {"models", cli::OptionKind::kValue, "folder with float.imfb and quant.imfb (default: the shipped models/weights)"},
    {"report", cli::OptionKind::kValue, "folder for report.md and the PNG plots (default ./imitfilm-eval)"},
    {"split", cli::OptionKind::kValue, "test (default), train or all"},
};

const char* style_name(int s) { return sim::to_string(static_cast<sim::Style>(s)); }

int argmax(const float* p, std::size_t n) {
  std::size_t b = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (p[k] > p[b]) b = k;
  return static_cast<int>(b);
}

struct Mse {
  double w = 0, v = 0, s = 0;
  long long n = 0;
  void add(const float* pred, const float* truth) {
    double ew = 0, ev = 0;
    for (int k = 0; k < 3; ++k) {
      ew += (pred[k] - truth[k]) * (pred[k] - truth[k]);
      ev += (pred[3 + k] - truth[3 + k]) * (pred[3 + k] - truth[3 + k]);
    }
    w += ew / 3.0;
    v += ev / 3.0;
    s += (pred[6] - truth[6]) * (pred[6] - truth[6]);
    ++n;
  }
  double mw() const { return n ? w / static_cast<double>(n) : 0; }
  double mv() const { return n ? v / static_cast<double>(n) : 0; }
  double ms() const { return n ? s / static_cast<double>(n) : 0; }
  double mean() const { return (mw() + mv() + ms()) / 3.0; }
};

using Confusion = std::array<std::array<int, kS>, kS>;  // [truth][predicted]

// The rollout error of Results::mse_roll_*: models/trainer/rollout.hpp.
void rollout(const models::fl::ActionNetwork& net, const float* v, const models::trainer::VideoEmbeddings& c, Mse& m) {
  models::trainer::rollout_actions(net, v, c, [&](int k, const float* predicted) {
    m.add(predicted, c.action.data() + (static_cast<std::size_t>(k) + 1) * kActionDim);
  });
}

double accuracy(const Confusion& c, int style = -1) {
  long long ok = 0, all = 0;
  for (int t = 0; t < kS; ++t) {
    if (style >= 0 && t != style) continue;
    for (int p = 0; p < kS; ++p) {
      all += c[t][p];
      if (p == t) ok += c[t][p];
    }
  }
  return all ? static_cast<double>(ok) / static_cast<double>(all) : 0.0;
}

// ---- plots (OpenCV drawing) ---------------------------------------------------------------------

void draw_confusion(const Confusion& c, const std::string& title, const std::string& path) {
  const int cell = 70, left = 120, top = 50;
  cv::Mat img(top + cell * kS + 110, left + cell * kS + 20, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, title, {10, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.7, {0, 0, 0}, 2);
  for (int t = 0; t < kS; ++t) {
    int row = 0;
    for (int p = 0; p < kS; ++p) row += c[t][p];
    for (int p = 0; p < kS; ++p) {
      const double f = row ? static_cast<double>(c[t][p]) / row : 0.0;
      const cv::Rect r(left + p * cell, top + t * cell, cell - 2, cell - 2);
      cv::rectangle(img, r, cv::Scalar(255 - 200 * f, 255 - 120 * f, 255 - 30 * f), cv::FILLED);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.2f", f);
      cv::putText(img, buf, {r.x + 12, r.y + 40}, cv::FONT_HERSHEY_SIMPLEX, 0.55, f > 0.6 ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 0), 1);
    }
    cv::putText(img, style_name(t), {5, top + t * cell + 40}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1);
  }
  for (int p = 0; p < kS; ++p) {
    cv::putText(img, style_name(p), {left + p * cell, top + kS * cell + 20 + 18 * (p % 2)}, cv::FONT_HERSHEY_SIMPLEX, 0.42,
                {0, 0, 0}, 1);
  }
  cv::putText(img, "rows: true style, columns: predicted", {10, top + kS * cell + 80}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              {80, 80, 80}, 1);
  cv::imwrite(path, img);
}

void draw_mse(const std::array<Mse, kS>& a, const std::array<Mse, kS>& b, const std::string& path) {
  const int w = 900, h = 420, left = 60, top = 40, bottom = 80;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, "Action MSE per style (blue: proposed, orange: Duan et al.)", {10, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6,
              {0, 0, 0}, 1);
  double vmax = 1e-9;
  for (int s = 0; s < kS; ++s)
    vmax = std::max({vmax, a[s].mw(), a[s].mv(), a[s].ms(), b[s].mw(), b[s].mv(), b[s].ms()});
  const int plot_h = h - top - bottom;
  const int group = (w - left - 20) / kS;
  for (int i = 0; i < kS; ++i) {
    const int s = kTableOrder[i];
    const double va[3] = {a[s].mw(), a[s].mv(), a[s].ms()}, vb[3] = {b[s].mw(), b[s].mv(), b[s].ms()};
    for (int q = 0; q < 3; ++q) {
      const int x = left + i * group + q * (group / 3);
      const int ha = static_cast<int>(plot_h * va[q] / vmax), hb = static_cast<int>(plot_h * vb[q] / vmax);
      cv::rectangle(img, cv::Rect(x, top + plot_h - ha, group / 7, std::max(ha, 1)), cv::Scalar(200, 110, 30), cv::FILLED);
      cv::rectangle(img, cv::Rect(x + group / 7, top + plot_h - hb, group / 7, std::max(hb, 1)), cv::Scalar(40, 140, 240), cv::FILLED);
      const char* lbl[3] = {"w", "v", "s"};
      cv::putText(img, lbl[q], {x + 4, top + plot_h + 15}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1);
    }
    cv::putText(img, style_name(s), {left + i * group, top + plot_h + 40}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1);
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "max %.4f", vmax);
  cv::putText(img, buf, {5, top + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {80, 80, 80}, 1);
  cv::line(img, {left - 5, top + plot_h}, {w - 10, top + plot_h}, {0, 0, 0}, 1);
  cv::imwrite(path, img);
}

// ---- evaluation ---------------------------------------------------------------------------------

struct Results {
  std::array<Confusion, models::nets::kBaselineCount> conf{};
  Confusion conf_quant{};
  std::array<Mse, kS> mse_prop{}, mse_duan{}, mse_quant{};
  // Persistence: a_{t+1} = a_t. A network no better than this has learnt nothing beyond
  // "keep doing what the camera does" (the closed loop needs it to change the action).
  std::array<Mse, kS> mse_hold{};
  // As in flight: over the whole clip the net's own previous w and v are its a_t (s is the true,
  // observed one), from the true a_0. Table 3 feeds the true a_t at every step, which hides the
  // drift that feedback of the net's own errors builds up (models/trainer/README.md, rollouts).
  std::array<Mse, kS> mse_roll_prop{}, mse_roll_duan{};
  long long quant_agree = 0, quant_total = 0;
  long long prefix_agree = 0, prefix_total = 0;  // every snippet prefix of every clip (growing demo)
  long long int_paths_compared = 0, int_paths_mismatch = 0;
  int clips = 0;
  int snippets = 0;
};

int run(int argc, char** argv) {
  cli::Args args;
  if (!args.parse(argc, argv, 1, kSpecs, sizeof kSpecs / sizeof kSpecs[0])) {
    return cli::fail(cli::kExitUsage, kName, "%s (see --help)", args.error());
  }
  if (args.help()) {
    cli::print_help(kName, "--data DIR [--models DIR] [--report DIR] --json",
                    "Evaluates trained models on the dataset's test split: confusion matrices of FG-only, BG-only,\n"
                    "FG+BG and FG+BG+Att; per-style MSE of w, v, s for the proposed loss and Duan et al.'s\n"
                    "(paper Table 3; the demo of each test clip is another test clip of the same style);\n"
                    "quantised vs float agreement; REPORT/report.md with PNG plots.",
                    kSpecs, sizeof kSpecs / sizeof kSpecs[0]);
    return cli::kExitOk;
  }
  const char* data = args.value("data");
  if (data == nullptr) return cli::fail(cli::kExitUsage, kName, "--data DIR is required");
#ifdef IMITFILM_SHIPPED_WEIGHTS_DIR
  const std::string models_dir = args.value_or("models", IMITFILM_SHIPPED_WEIGHTS_DIR);
#else
  const std::string models_dir = args.value_or("models", "models/weights");
#endif
  const std::string report_dir = args.value_or("report", "imitfilm-eval");
  const std::string split = args.value_or("split", "test");
  if (split != "test" && split != "train" && split != "all") return cli::fail(cli::kExitUsage, kName, "--split must be test, train or all");

  const auto t0 = std::chrono::steady_clock::now();
  auto fm = std::make_unique<models::nets::FloatModels>();
  auto qm = std::make_unique<models::nets::QuantModels>();
  models::blob::BlobHeader fh{}, qh{};
  {
    std::vector<std::uint8_t> b;
    const std::string p = (fs::path(models_dir) / "float.imfb").string();
    if (!tools::read_file_bytes(p, b)) return cli::fail(cli::kExitIo, kName, "cannot read %s (train first: imitfilm train --data DIR --out %s)", p.c_str(), models_dir.c_str());
    const auto st = models::nets::read_float_blob(b.data(), b.size(), *fm, &fh);
    if (st != models::blob::BlobStatus::kOk) return cli::fail(cli::kExitUsage, kName, "%s refused: %s", p.c_str(), models::blob::to_string(st));
    const std::string pq = (fs::path(models_dir) / "quant.imfb").string();
    if (!tools::read_file_bytes(pq, b)) return cli::fail(cli::kExitIo, kName, "cannot read %s", pq.c_str());
    const auto sq = models::nets::read_quant_blob(b.data(), b.size(), *qm, &qh);
    if (sq != models::blob::BlobStatus::kOk) return cli::fail(cli::kExitUsage, kName, "%s refused: %s", pq.c_str(), models::blob::to_string(sq));
  }
  auto inet = std::make_unique<models::nets::IntNetworks>();
  auto inet_scalar = std::make_unique<models::nets::IntNetworks>();
  if (inet->configure(*qm) != models::nets::IntStatus::kOk || inet_scalar->configure(*qm, qnn::Path::kScalar) != models::nets::IntStatus::kOk) {
    return cli::fail(cli::kExitUsage, kName, "quantised models refused by the runtime: layer %s: %s", inet->failed_layer(),
                     qnn::to_string(inet->layer_status()));
  }

  models::features::DatasetFeatures ds;
  try {
    ds = models::features::load_dataset(data);
  } catch (const std::exception& e) {
    return cli::fail(cli::kExitUsage, kName, "%s", e.what());
  }
  std::vector<models::features::ClipFeatures> clips;
  for (auto& c : ds.clips)
    if (split == "all" || (split == "test") != c.train) clips.push_back(std::move(c));
  if (clips.empty()) return cli::fail(cli::kExitUsage, kName, "%s has no %s clips", data, split.c_str());
  const auto vids = models::trainer::embed_all(*fm, clips, false);

  Results r;
  auto ws = std::make_unique<models::fl::StyleWorkspace>();
  std::vector<std::array<float, kStyleFeature>> vf(vids.size());
  // Integer pipeline per clip: int8 embeddings and style feature.
  std::vector<std::vector<std::int8_t>> qfg(vids.size()), qbg(vids.size());
  std::vector<std::array<std::int8_t, kStyleFeature>> vq(vids.size());
  for (std::size_t i = 0; i < vids.size(); ++i) {
    const auto& e = vids[i];
    const std::size_t t = static_cast<std::size_t>(e.steps);
    if (t == 0) continue;
    ++r.clips;
    r.snippets += e.steps;
    for (int b = 0; b < models::nets::kBaselineCount; ++b) {
      std::array<float, kStyleClasses> p{};
      models::nets::baseline_forward(*fm, static_cast<models::nets::Baseline>(b), e.fg.data(), e.bg.data(), t, *ws, p.data());
      r.conf[static_cast<std::size_t>(b)][static_cast<std::size_t>(e.style)][static_cast<std::size_t>(argmax(p.data(), kStyleClasses))]++;
    }
    std::array<float, kStyleClasses> pf{};
    models::fl::style_forward(fm->style, e.fg.data(), e.bg.data(), t, *ws, vf[i].data(), pf.data());
    qfg[i].resize(t * kFgEmbedding);
    qbg[i].resize(t * kBgEmbedding);
    std::vector<std::int8_t> sfg(t * kFgEmbedding), sbg(t * kBgEmbedding);
    for (std::size_t k = 0; k < t; ++k) {
      inet->encode_fg(clips[i].fg_snippet(static_cast<int>(k)), qfg[i].data() + k * kFgEmbedding);
      inet->encode_bg(clips[i].bg_snippet(static_cast<int>(k)), qbg[i].data() + k * kBgEmbedding);
      inet_scalar->encode_fg(clips[i].fg_snippet(static_cast<int>(k)), sfg.data() + k * kFgEmbedding);
      inet_scalar->encode_bg(clips[i].bg_snippet(static_cast<int>(k)), sbg.data() + k * kBgEmbedding);
    }
    std::array<float, kStyleClasses> lq{}, ls{};
    std::array<std::int8_t, kStyleFeature> vs{};
    inet->style(qfg[i].data(), qbg[i].data(), t, vq[i].data(), lq.data());
    inet_scalar->style(sfg.data(), sbg.data(), t, vs.data(), ls.data());
    ++r.int_paths_compared;
    if (sfg != qfg[i] || sbg != qbg[i] || vs != vq[i] || std::memcmp(lq.data(), ls.data(), sizeof lq) != 0) ++r.int_paths_mismatch;
    // Agreement on every prefix (the style after each snippet, as the segmentation feeds a demo).
    for (std::size_t pre = 1; pre < t; ++pre) {
      std::array<float, kStyleFeature> vp{};
      std::array<float, kStyleClasses> pp{}, lp{};
      std::array<std::int8_t, kStyleFeature> vqp{};
      models::fl::style_forward(fm->style, e.fg.data(), e.bg.data(), pre, *ws, vp.data(), pp.data());
      inet->style(qfg[i].data(), qbg[i].data(), pre, vqp.data(), lp.data());
      ++r.prefix_total;
      if (argmax(pp.data(), kStyleClasses) == argmax(lp.data(), kStyleClasses)) ++r.prefix_agree;
    }
    ++r.prefix_total;
    const int qa = argmax(lq.data(), kStyleClasses), fa = argmax(pf.data(), kStyleClasses);
    if (qa == fa) ++r.prefix_agree;
    r.conf_quant[static_cast<std::size_t>(e.style)][static_cast<std::size_t>(qa)]++;
    ++r.quant_total;
    if (qa == fa) ++r.quant_agree;
  }
  // Table 3: the demo of clip i is the next clip of the same style in the split (cyclically).
  for (std::size_t i = 0; i < vids.size(); ++i) {
    const auto& c = vids[i];
    if (c.steps < 2) continue;
    std::size_t d = i;
    for (std::size_t k = 1; k <= vids.size(); ++k) {
      const std::size_t j = (i + k) % vids.size();
      if (j != i && vids[j].style == c.style && vids[j].steps > 0) {
        d = j;
        break;
      }
    }
    for (int k = 0; k + 1 < c.steps; ++k) {
      const std::size_t kk = static_cast<std::size_t>(k);
      const float* a = c.action.data() + kk * kActionDim;
      const float* a1 = a + kActionDim;
      std::array<float, models::kContextDim> ctx{};
      std::array<float, kActionDim> pp{}, pd{}, pq{};
      models::fl::action_context(fm->action, vf[d].data(), c.fg.data() + kk * kFgEmbedding, c.bg.data() + kk * kBgEmbedding, ctx.data());
      models::fl::action_next(fm->action, ctx.data(), a, pp.data());
      models::fl::action_context(fm->action_duan, vf[d].data(), c.fg.data() + kk * kFgEmbedding, c.bg.data() + kk * kBgEmbedding, ctx.data());
      models::fl::action_next(fm->action_duan, ctx.data(), a, pd.data());
      inet->action(vq[d].data(), qfg[i].data() + kk * kFgEmbedding, qbg[i].data() + kk * kBgEmbedding, a, pq.data());
      r.mse_prop[static_cast<std::size_t>(c.style)].add(pp.data(), a1);
      r.mse_duan[static_cast<std::size_t>(c.style)].add(pd.data(), a1);
      r.mse_quant[static_cast<std::size_t>(c.style)].add(pq.data(), a1);
      r.mse_hold[static_cast<std::size_t>(c.style)].add(a, a1);
    }
    rollout(fm->action, vf[d].data(), c, r.mse_roll_prop[static_cast<std::size_t>(c.style)]);
    rollout(fm->action_duan, vf[d].data(), c, r.mse_roll_duan[static_cast<std::size_t>(c.style)]);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Averages over styles (each style weighs the same, as the paper's table rows).
  auto avg = [](const std::array<Mse, kS>& m) {
    double s = 0;
    int n = 0;
    for (const Mse& x : m)
      if (x.n) {
        s += x.mean();
        ++n;
      }
    return n ? s / n : 0.0;
  };
  const double prop_avg = avg(r.mse_prop), duan_avg = avg(r.mse_duan), quant_avg = avg(r.mse_quant);
  const double hold_avg = avg(r.mse_hold);
  const double roll_prop_avg = avg(r.mse_roll_prop), roll_duan_avg = avg(r.mse_roll_duan);
  const double agree = r.quant_total ? static_cast<double>(r.quant_agree) / static_cast<double>(r.quant_total) : 0.0;
  const double prefix_agree =
      r.prefix_total ? static_cast<double>(r.prefix_agree) / static_cast<double>(r.prefix_total) : 0.0;

  // ---- report ----
  std::error_code ec;
  fs::create_directories(report_dir, ec);
  const std::string names[4] = {"fg_only", "bg_only", "fg_bg", "fg_bg_att"};
  for (int b = 0; b < models::nets::kBaselineCount; ++b) {
    char title[96];
    std::snprintf(title, sizeof title, "%s  (accuracy %.3f)", models::nets::to_string(static_cast<models::nets::Baseline>(b)),
                  accuracy(r.conf[static_cast<std::size_t>(b)]));
    draw_confusion(r.conf[static_cast<std::size_t>(b)], title, (fs::path(report_dir) / ("confusion_" + names[b] + ".png")).string());
  }
  draw_mse(r.mse_prop, r.mse_duan, (fs::path(report_dir) / "action_mse.png").string());
  {
    std::ofstream md((fs::path(report_dir) / "report.md").string());
    char line[512];
    md << "# ImitFilm model evaluation\n\n";
    std::snprintf(line, sizeof line, "Data `%s` (%s split: %d clips, %d snippets), models `%s` (training-data digest %016llx, seed %llu). %.1f s.\n\n",
                  data, split.c_str(), r.clips, r.snippets, models_dir.c_str(), static_cast<unsigned long long>(fh.data_digest),
                  static_cast<unsigned long long>(fh.seed), wall);
    md << line;
    md << "## Style classification (paper Fig. 7)\n\n| baseline | overall |";
    for (int s = 0; s < kS; ++s) md << ' ' << style_name(s) << " |";
    md << "\n|---|---|";
    for (int s = 0; s < kS; ++s) md << "---|";
    md << "\n";
    for (int b = 0; b < models::nets::kBaselineCount; ++b) {
      std::snprintf(line, sizeof line, "| %s | %.3f |", models::nets::to_string(static_cast<models::nets::Baseline>(b)), accuracy(r.conf[static_cast<std::size_t>(b)]));
      md << line;
      for (int s = 0; s < kS; ++s) {
        std::snprintf(line, sizeof line, " %.3f |", accuracy(r.conf[static_cast<std::size_t>(b)], s));
        md << line;
      }
      md << "\n";
    }
    md << "\n";
    for (int b = 0; b < models::nets::kBaselineCount; ++b) md << "![" << names[b] << "](confusion_" << names[b] << ".png)\n";
    md << "\n## Action prediction (paper Table 3): MSE of w (rad/s), v, s\n\n";
    md << "| style | proposed w | v | s | Duan et al. w | v | s | hold a_t w | v | s |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (int i = 0; i < kS; ++i) {
      const int s = kTableOrder[i];
      const auto& mp = r.mse_prop[static_cast<std::size_t>(s)];
      const auto& mdn = r.mse_duan[static_cast<std::size_t>(s)];
      const auto& mh = r.mse_hold[static_cast<std::size_t>(s)];
      std::snprintf(line, sizeof line, "| %s | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f |\n", style_name(s), mp.mw(),
                    mp.mv(), mp.ms(), mdn.mw(), mdn.mv(), mdn.ms(), mh.mw(), mh.mv(), mh.ms());
      md << line;
    }
    std::snprintf(line, sizeof line, "\nMean over styles and (w, v, s): proposed %.5f, Duan et al. %.5f, holding the current action %.5f.\n\n"
                  "![mse](action_mse.png)\n\n", prop_avg, duan_avg, hold_avg);
    md << line;
    md << "## Rolled out as in flight (the net's own w and v fed back, true s): MSE of w, v, s\n\n";
    md << "| style | proposed w | v | s | Duan et al. w | v | s |\n|---|---|---|---|---|---|---|\n";
    for (int i = 0; i < kS; ++i) {
      const int s = kTableOrder[i];
      const auto& mp = r.mse_roll_prop[static_cast<std::size_t>(s)];
      const auto& mdn = r.mse_roll_duan[static_cast<std::size_t>(s)];
      std::snprintf(line, sizeof line, "| %s | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f |\n", style_name(s), mp.mw(), mp.mv(), mp.ms(),
                    mdn.mw(), mdn.mv(), mdn.ms());
      md << line;
    }
    std::snprintf(line, sizeof line, "\nMean over styles and (w, v, s): proposed %.5f, Duan et al. %.5f.\n\n", roll_prop_avg,
                  roll_duan_avg);
    md << line;
    md << "## Quantised (int8, kernels/qnn) versus float\n\n";
    std::snprintf(line, sizeof line,
                  "- style top-1 agreement: %.4f (%lld/%lld clips), %.4f over every snippet prefix (%lld/%lld); quantised accuracy %.3f\n"
                  "- action MSE (mean over styles): float %.5f, quantised %.5f (%+.1f %%)\n"
                  "- scalar vs %s kernel path: %lld/%lld clips bit-identical\n",
                  agree, r.quant_agree, r.quant_total, prefix_agree, r.prefix_agree, r.prefix_total, accuracy(r.conf_quant), prop_avg, quant_avg,
                  prop_avg > 0 ? 100.0 * (quant_avg - prop_avg) / prop_avg : 0.0, qnn::path_name(qnn::best_path()),
                  r.int_paths_compared - r.int_paths_mismatch, r.int_paths_compared);
    md << line;
  }

  if (args.json()) {
    cli::JsonWriter j(stdout, true);
    j.begin_object();
    j.field("data", data).field("split", split.c_str()).field("models", models_dir.c_str());
    j.field("clips", r.clips).field("snippets", r.snippets);
    j.key("styles").begin_array();
    for (int s = 0; s < kS; ++s) j.value(style_name(s));
    j.end_array();
    j.key("baselines").begin_array();
    for (int b = 0; b < models::nets::kBaselineCount; ++b) {
      j.begin_object().field("name", models::nets::to_string(static_cast<models::nets::Baseline>(b)));
      j.field("accuracy", accuracy(r.conf[static_cast<std::size_t>(b)]));
      j.key("per_style_accuracy").begin_array();
      for (int s = 0; s < kS; ++s) j.value(accuracy(r.conf[static_cast<std::size_t>(b)], s));
      j.end_array();
      j.key("confusion").begin_array();
      for (int t = 0; t < kS; ++t) {
        j.begin_array();
        for (int p = 0; p < kS; ++p) j.value(r.conf[static_cast<std::size_t>(b)][static_cast<std::size_t>(t)][static_cast<std::size_t>(p)]);
        j.end_array();
      }
      j.end_array().end_object();
    }
    j.end_array();
    j.key("table3").begin_array();
    for (int i = 0; i < kS; ++i) {
      const std::size_t s = static_cast<std::size_t>(kTableOrder[i]);
      j.begin_object().field("style", style_name(kTableOrder[i])).field("snippets", r.mse_prop[s].n);
      j.key("proposed").begin_object().field("w", r.mse_prop[s].mw()).field("v", r.mse_prop[s].mv()).field("s", r.mse_prop[s].ms()).end_object();
      j.key("duan").begin_object().field("w", r.mse_duan[s].mw()).field("v", r.mse_duan[s].mv()).field("s", r.mse_duan[s].ms()).end_object();
      j.key("quantized").begin_object().field("w", r.mse_quant[s].mw()).field("v", r.mse_quant[s].mv()).field("s", r.mse_quant[s].ms()).end_object();
      j.key("hold").begin_object().field("w", r.mse_hold[s].mw()).field("v", r.mse_hold[s].mv()).field("s", r.mse_hold[s].ms()).end_object();
      j.key("rollout_proposed").begin_object().field("w", r.mse_roll_prop[s].mw()).field("v", r.mse_roll_prop[s].mv());
      j.field("s", r.mse_roll_prop[s].ms()).end_object();
      j.key("rollout_duan").begin_object().field("w", r.mse_roll_duan[s].mw()).field("v", r.mse_roll_duan[s].mv());
      j.field("s", r.mse_roll_duan[s].ms()).end_object();
      j.end_object();
    }
    j.end_array();
    j.field("mse_mean_proposed", prop_avg).field("mse_mean_duan", duan_avg).field("mse_mean_quantized", quant_avg);
    j.field("mse_mean_hold", hold_avg);
    j.field("rollout_mse_mean_proposed", roll_prop_avg).field("rollout_mse_mean_duan", roll_duan_avg);
    j.key("quantized").begin_object();
    j.field("style_top1_agreement", agree).field("prefix_top1_agreement", prefix_agree);
    j.field("prefixes", r.prefix_total).field("accuracy", accuracy(r.conf_quant));
    j.field("action_mse_increase", prop_avg > 0 ? (quant_avg - prop_avg) / prop_avg : 0.0);
    j.field("kernel_path", qnn::path_name(qnn::best_path()));
    j.field("paths_bit_identical", r.int_paths_mismatch == 0).field("clips_compared", r.int_paths_compared);
    j.end_object();
    j.field("report", (fs::path(report_dir) / "report.md").string().c_str()).field("wall_s", wall);
    j.end_object();
    j.finish();
  } else {
    std::printf("%s: FG+BG+Att accuracy %.3f, agreement int8/float %.4f, MSE proposed %.5f / Duan %.5f; report %s\n", kName,
                accuracy(r.conf[3]), agree, prop_avg, duan_avg, (fs::path(report_dir) / "report.md").string().c_str());
  }
  return cli::kExitOk;
}

}  // namespace

IMITFILM_COMMAND("eval", "evaluate trained models: confusion matrices, Table 3 MSE, int8 agreement, report", run);

#endif  // IMITFILM_HAVE_TRAINER_DATA
