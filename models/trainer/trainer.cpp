// The only translation unit of the project's models that includes libtorch (TRN-001).

#include "models/trainer/trainer.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>

#include "models/trainer/dtw.hpp"
#include "models/trainer/embed.hpp"
#include "models/trainer/rollout.hpp"
#include "models/trainer/scratch.hpp"

namespace imitfilm::models::trainer {

namespace {

using torch::Tensor;
namespace tnn = torch::nn;
using features::ClipFeatures;

constexpr std::int64_t kT = static_cast<std::int64_t>(kSnippetLen);

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ---- libtorch <-> float reference weights -------------------------------------------------------

template <std::size_t N>
void copy_out(const Tensor& t, std::array<float, N>& dst) {
  const Tensor c = t.detach().contiguous().to(torch::kFloat32);
  TORCH_CHECK(static_cast<std::size_t>(c.numel()) == N, "weight size mismatch");
  std::memcpy(dst.data(), c.data_ptr<float>(), N * sizeof(float));
}
template <std::size_t N>
void copy_in(const std::array<float, N>& src, Tensor t) {
  torch::NoGradGuard ng;
  TORCH_CHECK(static_cast<std::size_t>(t.numel()) == N, "weight size mismatch");
  t.copy_(torch::from_blob(const_cast<float*>(src.data()), t.sizes(), torch::kFloat32));
}

template <std::size_t In, std::size_t H>
void export_lstm(tnn::LSTM& l, fl::LstmWeights<In, H>& w) {
  copy_out(l->named_parameters()["weight_ih_l0"], w.w_ih);
  copy_out(l->named_parameters()["weight_hh_l0"], w.w_hh);
  copy_out(l->named_parameters()["bias_ih_l0"], w.b_ih);
  copy_out(l->named_parameters()["bias_hh_l0"], w.b_hh);
}
template <std::size_t In, std::size_t H>
void import_lstm(const fl::LstmWeights<In, H>& w, tnn::LSTM& l) {
  copy_in(w.w_ih, l->named_parameters()["weight_ih_l0"]);
  copy_in(w.w_hh, l->named_parameters()["weight_hh_l0"]);
  copy_in(w.b_ih, l->named_parameters()["bias_ih_l0"]);
  copy_in(w.b_hh, l->named_parameters()["bias_hh_l0"]);
}
template <std::size_t In, std::size_t Out>
void export_linear(tnn::Linear& l, fl::LinearWeights<In, Out>& w) {
  copy_out(l->weight, w.w);
  copy_out(l->bias, w.b);
}
template <std::size_t In, std::size_t Out>
void import_linear(const fl::LinearWeights<In, Out>& w, tnn::Linear& l) {
  copy_in(w.w, l->weight);
  copy_in(w.b, l->bias);
}

tnn::LSTM make_lstm(std::int64_t in, std::int64_t h) { return tnn::LSTM(tnn::LSTMOptions(in, h)); }

// ---- Adamax (Kingma & Ba, as torch.optim.Adamax: betas 0.9 / 0.999, eps 1e-8) ------------------
// libtorch 1.13's C++ API has no Adamax, so it is written here, step for step like PyTorch's:
//   m = b1 m + (1 - b1) g;  u = max(b2 u, |g| + eps);  p -= lr / (1 - b1^t) * m / u

class Adamax {
 public:
  Adamax(std::vector<Tensor> params, double lr) : params_(std::move(params)), lr_(lr) {
    for (const Tensor& p : params_) {
      m_.push_back(torch::zeros_like(p));
      u_.push_back(torch::zeros_like(p));
    }
  }
  void zero_grad() {
    for (Tensor& p : params_)
      if (p.grad().defined()) p.mutable_grad().zero_();
  }
  void step() {
    torch::NoGradGuard ng;
    ++t_;
    const double clr = lr_ / (1.0 - std::pow(kBeta1, static_cast<double>(t_)));
    for (std::size_t i = 0; i < params_.size(); ++i) {
      const Tensor& g = params_[i].grad();
      if (!g.defined()) continue;
      m_[i].mul_(kBeta1).add_(g, 1.0 - kBeta1);
      u_[i] = torch::maximum(u_[i] * kBeta2, g.abs() + kEps);
      params_[i].addcdiv_(m_[i], u_[i], -clr);
    }
  }

 private:
  static constexpr double kBeta1 = 0.9, kBeta2 = 0.999, kEps = 1e-8;
  std::vector<Tensor> params_, m_, u_;
  double lr_;
  std::int64_t t_ = 0;
};

// ---- autoencoders (TRN-002) ---------------------------------------------------------------------

struct AutoencoderImpl : tnn::Module {
  AutoencoderImpl(std::int64_t in, std::int64_t h)
      : enc(register_module("enc", make_lstm(in, h))),
        dec(register_module("dec", make_lstm(h, h))),
        out(register_module("out", tnn::Linear(h, in))) {}
  // x: [8, B, in] -> (reconstruction [8, B, in], embedding [B, h])
  std::pair<Tensor, Tensor> forward(const Tensor& x) {
    auto r = enc->forward(x);
    Tensor h = std::get<0>(std::get<1>(r))[0];
    Tensor rep = h.unsqueeze(0).expand({x.size(0), x.size(1), h.size(1)}).contiguous();
    Tensor y = std::get<0>(dec->forward(rep));
    return {out->forward(y), h};
  }
  tnn::LSTM enc, dec;
  tnn::Linear out;
};
TORCH_MODULE(Autoencoder);

// ---- style networks (TRN-003, TRN-004) ----------------------------------------------------------

enum class StyleKind { kAtt, kFgOnly, kBgOnly, kFgBg };

struct StyleNetImpl : tnn::Module {
  StyleNetImpl(StyleKind k, float input_dropout = 0.0f, float feature_dropout = 0.0f)
      : kind(k), p_in(input_dropout), p_feat(feature_dropout) {
    const std::int64_t fe = static_cast<std::int64_t>(kFgEmbedding), be = static_cast<std::int64_t>(kBgEmbedding);
    std::int64_t feat = 0;
    if (k == StyleKind::kFgOnly) {
      fg = register_module("fg", make_lstm(fe, static_cast<std::int64_t>(nets::kFgOnlyHidden)));
      feat = static_cast<std::int64_t>(nets::kFgOnlyHidden);
    } else if (k == StyleKind::kBgOnly) {
      bg = register_module("bg", make_lstm(be, static_cast<std::int64_t>(nets::kBgOnlyHidden)));
      feat = static_cast<std::int64_t>(nets::kBgOnlyHidden);
    } else {
      fg = register_module("fg", make_lstm(fe, static_cast<std::int64_t>(kStyleFgHidden)));
      bg = register_module("bg", make_lstm(be, static_cast<std::int64_t>(kStyleBgHidden)));
      feat = static_cast<std::int64_t>(kStyleFeature);
      if (k == StyleKind::kAtt) {
        att_fg = register_module("att_fg", tnn::Linear(static_cast<std::int64_t>(kStyleFgHidden), 1));
        att_bg = register_module("att_bg", tnn::Linear(static_cast<std::int64_t>(kStyleBgHidden), 1));
      }
    }
    cls = register_module("cls", tnn::Linear(feat, static_cast<std::int64_t>(kStyleClasses)));
  }

  static Tensor pool(const Tensor& cs, tnn::Linear& att, const Tensor& mask, Tensor& beta) {
    Tensor s = att->forward(cs).squeeze(-1);                  // [T, B]
    s = s.masked_fill(mask.logical_not(), -1e30);
    beta = torch::softmax(s, 0);
    return (beta.unsqueeze(-1) * cs).sum(0);                  // [B, H]
  }
  static Tensor last(const Tensor& cs, const Tensor& len) {
    Tensor idx = (len - 1).view({1, -1, 1}).expand({1, cs.size(1), cs.size(2)});
    return cs.gather(0, idx).squeeze(0);
  }

  // fg [T, B, 32], bg [T, B, 64], mask [T, B] bool, len [B] int64 -> logits [B, 5]
  Tensor forward(const Tensor& fge_in, const Tensor& bge_in, const Tensor& mask, const Tensor& len, Tensor* beta_fg,
                 Tensor* beta_bg) {
    // Dropout only while training (regularisation); in eval mode the nets are exactly the float
    // reference's.
    const Tensor fge = p_in > 0 ? torch::dropout(fge_in, p_in, is_training()) : fge_in;
    const Tensor bge = p_in > 0 ? torch::dropout(bge_in, p_in, is_training()) : bge_in;
    Tensor feat;
    if (kind == StyleKind::kFgOnly) {
      feat = last(std::get<0>(fg->forward(fge)), len);
    } else if (kind == StyleKind::kBgOnly) {
      feat = last(std::get<0>(bg->forward(bge)), len);
    } else {
      Tensor cf = std::get<0>(fg->forward(fge));
      Tensor cb = std::get<0>(bg->forward(bge));
      if (kind == StyleKind::kAtt) {
        Tensor bf, bb;
        feat = torch::cat({pool(cf, att_fg, mask, bf), pool(cb, att_bg, mask, bb)}, 1);
        if (beta_fg) *beta_fg = bf;
        if (beta_bg) *beta_bg = bb;
      } else {
        feat = torch::cat({last(cf, len), last(cb, len)}, 1);
      }
    }
    if (p_feat > 0) feat = torch::dropout(feat, p_feat, is_training());
    return cls->forward(feat);
  }
  StyleKind kind;
  double p_in, p_feat;
  tnn::LSTM fg{nullptr}, bg{nullptr};
  tnn::Linear att_fg{nullptr}, att_bg{nullptr}, cls{nullptr};
};
TORCH_MODULE(StyleNet);

// ---- action network (TRN-005) -------------------------------------------------------------------

struct ActionNetImpl : tnn::Module {
  ActionNetImpl()
      : m1a(register_module("m1a", tnn::Linear(static_cast<std::int64_t>(kContextIn), static_cast<std::int64_t>(kContextHidden)))),
        m1b(register_module("m1b", tnn::Linear(static_cast<std::int64_t>(kContextHidden), static_cast<std::int64_t>(kContextDim)))),
        m2a(register_module("m2a", tnn::Linear(static_cast<std::int64_t>(kActionIn), static_cast<std::int64_t>(kActionHidden)))),
        m2b(register_module("m2b", tnn::Linear(static_cast<std::int64_t>(kActionHidden), static_cast<std::int64_t>(kActionDim)))) {}
  Tensor context(const Tensor& x) { return m1b->forward(torch::relu(m1a->forward(x))); }
  // MLP 2 gives the change of the action; the next action is the current one plus that change
  // (models/float/README.md, "The action is residual").
  Tensor next(const Tensor& ctx, const Tensor& a) { return a + m2b->forward(torch::relu(m2a->forward(torch::cat({ctx, a}, 1)))); }
  tnn::Linear m1a, m1b, m2a, m2b;
};
TORCH_MODULE(ActionNet);

void export_action(ActionNet& n, fl::ActionNetwork& w) {
  export_linear(n->m1a, w.mlp1_a);
  export_linear(n->m1b, w.mlp1_b);
  export_linear(n->m2a, w.mlp2_a);
  export_linear(n->m2b, w.mlp2_b);
}
void import_action(const fl::ActionNetwork& w, ActionNet& n) {
  import_linear(w.mlp1_a, n->m1a);
  import_linear(w.mlp1_b, n->m1b);
  import_linear(w.mlp2_a, n->m2a);
  import_linear(w.mlp2_b, n->m2b);
}

// ---- data helpers -------------------------------------------------------------------------------

// All snippets of the clips (and their flips) as [8, N, dim], raw values.
Tensor snippet_tensor(const std::vector<ClipFeatures>& clips, bool bg) {
  const std::size_t dim = bg ? kBgFeature : kFgFeature;
  std::vector<float> buf;
  std::int64_t n = 0;
  for (const ClipFeatures& c : clips) {
    for (int k = 0; k < c.snippets(); ++k) {
      const float* s = bg ? c.bg_snippet(k) : c.fg_snippet(k);
      buf.insert(buf.end(), s, s + kSnippetLen * dim);
      ++n;
    }
  }
  Tensor t = torch::from_blob(buf.data(), {n, kT, static_cast<std::int64_t>(dim)}, torch::kFloat32).clone();
  return t.transpose(0, 1).contiguous();  // [8, N, dim]
}

// Per-input-dimension scale so the encoders see values of about unit size; folded into w_ih at
// export (x / s -> W diag(1/s)), so the float reference and the runtime take the raw features.
Tensor input_scale(const Tensor& x) {
  Tensor s = x.reshape({-1, x.size(2)}).pow(2).mean(0).sqrt();
  return torch::clamp_min(s, 1e-3);
}

template <std::size_t In, std::size_t H>
void fold_input_scale(fl::LstmWeights<In, H>& w, const Tensor& scale) {
  const Tensor s = scale.contiguous();
  const float* sp = s.data_ptr<float>();
  for (std::size_t r = 0; r < 4 * H; ++r)
    for (std::size_t i = 0; i < In; ++i) w.w_ih[r * In + i] /= sp[i];
}

template <std::size_t In, std::size_t H>
double train_autoencoder(const Tensor& raw, const TrainConfig& cfg, std::mt19937_64& rng, fl::LstmWeights<In, H>& out,
                         const std::string& stage, const ProgressFn& progress) {
  const Tensor scale = input_scale(raw);
  const Tensor x = raw / scale;  // [8, N, in]
  Autoencoder ae(static_cast<std::int64_t>(In), static_cast<std::int64_t>(H));
  Adamax opt(ae->parameters(), cfg.lr);
  const std::int64_t n = x.size(1);
  std::vector<std::int64_t> idx(static_cast<std::size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  double last = 0.0;
  for (int ep = 1; ep <= cfg.ae_epochs; ++ep) {
    std::shuffle(idx.begin(), idx.end(), rng);
    double sum = 0.0;
    int batches = 0;
    for (std::int64_t b0 = 0; b0 < n; b0 += cfg.ae_batch) {
      const std::int64_t b1 = std::min<std::int64_t>(n, b0 + cfg.ae_batch);
      Tensor bi = torch::from_blob(idx.data() + b0, {b1 - b0}, torch::kInt64).clone();
      Tensor xb = x.index_select(1, bi);
      auto [rec, emb] = ae->forward(xb);
      Tensor loss = torch::mse_loss(rec, xb);
      opt.zero_grad();
      loss.backward();
      opt.step();
      sum += loss.item<double>();
      ++batches;
    }
    last = sum / std::max(1, batches);
    if (progress) progress(stage, ep, cfg.ae_epochs, last);
  }
  export_lstm(ae->enc, out);
  fold_input_scale(out, scale);
  return last;
}

struct StyleBatch {
  Tensor fg, bg, mask, len, y, inv_t;
};

// A lead-in: snippets [s0, s1) of another video, played before a training sequence (video < 0: none).
struct LeadIn {
  std::int64_t video = -1;
  int s0 = 0, s1 = 0;
  int length() const { return video < 0 ? 0 : s1 - s0; }
};

// Pads the chosen (possibly cropped, possibly led in) sequences to the longest one.
StyleBatch make_style_batch(const std::vector<VideoEmbeddings>& vids, const std::vector<std::int64_t>& pick,
                            const std::vector<std::pair<int, int>>& ranges, const std::vector<LeadIn>& leads) {
  std::int64_t tmax = 0;
  for (std::size_t j = 0; j < ranges.size(); ++j) {
    tmax = std::max<std::int64_t>(tmax, ranges[j].second - ranges[j].first + leads[j].length());
  }
  const std::int64_t b = static_cast<std::int64_t>(pick.size());
  const std::int64_t fe = static_cast<std::int64_t>(kFgEmbedding), be = static_cast<std::int64_t>(kBgEmbedding);
  std::vector<float> fg(static_cast<std::size_t>(tmax * b * fe), 0.0f), bg(static_cast<std::size_t>(tmax * b * be), 0.0f);
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(tmax * b), 0);
  std::vector<std::int64_t> len(static_cast<std::size_t>(b)), y(static_cast<std::size_t>(b));
  std::vector<float> inv_t(static_cast<std::size_t>(b));
  for (std::int64_t j = 0; j < b; ++j) {
    const VideoEmbeddings& v = vids[static_cast<std::size_t>(pick[static_cast<std::size_t>(j)])];
    const auto [s0, s1] = ranges[static_cast<std::size_t>(j)];
    const LeadIn& lead = leads[static_cast<std::size_t>(j)];
    std::int64_t tt = 0;
    const auto put = [&](const VideoEmbeddings& src, int t) {
      std::copy_n(src.fg.data() + static_cast<std::size_t>(t) * kFgEmbedding, kFgEmbedding,
                  fg.data() + static_cast<std::size_t>((tt * b + j) * fe));
      std::copy_n(src.bg.data() + static_cast<std::size_t>(t) * kBgEmbedding, kBgEmbedding,
                  bg.data() + static_cast<std::size_t>((tt * b + j) * be));
      mask[static_cast<std::size_t>(tt * b + j)] = 1;
      ++tt;
    };
    if (lead.video >= 0) {
      for (int t = lead.s0; t < lead.s1; ++t) put(vids[static_cast<std::size_t>(lead.video)], t);
    }
    for (int t = s0; t < s1; ++t) put(v, t);
    len[static_cast<std::size_t>(j)] = tt;
    y[static_cast<std::size_t>(j)] = v.style;  // the style of the latest part: the current style
    inv_t[static_cast<std::size_t>(j)] = 1.0f / static_cast<float>(tt);
  }
  StyleBatch sb;
  sb.fg = torch::from_blob(fg.data(), {tmax, b, fe}, torch::kFloat32).clone();
  sb.bg = torch::from_blob(bg.data(), {tmax, b, be}, torch::kFloat32).clone();
  sb.mask = torch::from_blob(mask.data(), {tmax, b}, torch::kUInt8).clone().to(torch::kBool);
  sb.len = torch::from_blob(len.data(), {b}, torch::kInt64).clone();
  sb.y = torch::from_blob(y.data(), {b}, torch::kInt64).clone();
  sb.inv_t = torch::from_blob(inv_t.data(), {b}, torch::kFloat32).clone();
  return sb;
}

StyleNet train_style(StyleKind kind, const std::vector<VideoEmbeddings>& vids, const TrainConfig& cfg,
                     std::mt19937_64& rng, const std::string& stage, const ProgressFn& progress, double& final_loss) {
  StyleNet net(kind, cfg.style_input_dropout, cfg.style_feature_dropout);
  net->train();
  Adamax opt(net->parameters(), cfg.lr);
  // Each epoch sees every video style_crops times, each time as its own random crop (or whole):
  // a paper-size set has only ~200 videos with flips, too few sequences for the LSTMs alone.
  const std::size_t per_video = static_cast<std::size_t>(std::max(1, cfg.style_crops));
  std::vector<std::int64_t> idx(vids.size() * per_video);
  std::iota(idx.begin(), idx.end(), 0);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  for (int ep = 1; ep <= cfg.style_epochs; ++ep) {
    // Crops first, then batches of similar length (less padding: the LSTMs run to the longest
    // sequence of a batch), then the batches in random order. Sample q is video q / per_video.
    std::vector<std::pair<int, int>> crop(idx.size());
    std::vector<LeadIn> lead(idx.size());
    for (std::size_t p = 0; p < idx.size(); ++p) {
      const int t = vids[p / per_video].steps;
      int s0 = 0, s1 = t;
      if (cfg.style_switch_prob > 0.0f && t >= 2 && u01(rng) < cfg.style_switch_prob) {
        // A style switch (the mixed demos of DESIGN.md section 7): a stretch of a video of another
        // style, then 2..8 snippets of this one, labelled with this one's style. The network learns
        // that the latest snippets decide, so after a cut in style its probability of the old style
        // falls as the paper's 0.6 rule expects; whole single-style sequences keep their label.
        std::uniform_int_distribution<std::size_t> uv(0, vids.size() - 1);
        std::size_t other = uv(rng);
        for (int tries = 0; tries < 16 && (vids[other].style == vids[p / per_video].style || vids[other].steps < 3); ++tries) {
          other = uv(rng);
        }
        if (vids[other].style != vids[p / per_video].style && vids[other].steps >= 3) {
          std::uniform_int_distribution<int> ut(2, std::min(t, 8));
          const int l = ut(rng);
          std::uniform_int_distribution<int> us(0, t - l);
          s0 = us(rng);
          s1 = s0 + l;
          const int lt = vids[other].steps;
          std::uniform_int_distribution<int> ull(3, std::min(lt, 16));
          const int ll = ull(rng);
          std::uniform_int_distribution<int> uls(0, lt - ll);
          const int l0 = uls(rng);
          lead[p] = LeadIn{static_cast<std::int64_t>(other), l0, l0 + ll};
          crop[p] = {s0, s1};
          continue;
        }
      }
      if (t > 4 && u01(rng) < cfg.style_crop_prob) {
        // A random contiguous crop of at least half the video (robustness to where a demo starts
        // and ends; the segmentation feeds growing prefixes).
        std::uniform_int_distribution<int> ul(std::max(3, t / 2), t);
        const int l = ul(rng);
        std::uniform_int_distribution<int> us(0, t - l);
        s0 = us(rng);
        s1 = s0 + l;
      }
      crop[p] = {s0, s1};
    }
    std::shuffle(idx.begin(), idx.end(), rng);
    const auto length = [&](std::int64_t q) {
      const auto u = static_cast<std::size_t>(q);
      return crop[u].second - crop[u].first + lead[u].length();
    };
    std::stable_sort(idx.begin(), idx.end(), [&](std::int64_t a, std::int64_t b) { return length(a) < length(b); });
    std::vector<std::size_t> starts;
    for (std::size_t b0 = 0; b0 < idx.size(); b0 += static_cast<std::size_t>(cfg.style_batch)) starts.push_back(b0);
    std::shuffle(starts.begin(), starts.end(), rng);
    double sum = 0.0;
    int batches = 0;
    for (std::size_t b0 : starts) {
      const std::size_t b1 = std::min(idx.size(), b0 + static_cast<std::size_t>(cfg.style_batch));
      std::vector<std::int64_t> pick;
      std::vector<std::pair<int, int>> ranges;
      std::vector<LeadIn> leads;
      for (std::size_t q = b0; q < b1; ++q) {
        const auto sample = static_cast<std::size_t>(idx[q]);
        pick.push_back(static_cast<std::int64_t>(sample / per_video));
        ranges.push_back(crop[sample]);
        leads.push_back(lead[sample]);
      }
      StyleBatch sb = make_style_batch(vids, pick, ranges, leads);
      Tensor bf, bb;
      Tensor logits = net->forward(sb.fg, sb.bg, sb.mask, sb.len, &bf, &bb);
      Tensor loss = torch::cross_entropy_loss(logits, sb.y);
      if (kind == StyleKind::kAtt) {
        // Paper Eq. 4: (lambda / T) sum_t ||beta_t||_2 for each branch. beta_t is a scalar per step,
        // so the term is (lambda / T) sum_t |beta_t| (see README: it equals lambda / T).
        Tensor reg = (bf.abs().sum(0) + bb.abs().sum(0)) * sb.inv_t * cfg.attention_lambda;
        loss = loss + reg.mean();
      }
      opt.zero_grad();
      loss.backward();
      opt.step();
      sum += loss.item<double>();
      ++batches;
    }
    final_loss = sum / std::max(1, batches);
    if (progress) progress(stage, ep, cfg.style_epochs, final_loss);
  }
  return net;
}

// One training tuple of the action network.
struct ActionTuples {
  std::vector<float> v, fg, bg, ac, ac1, as, as1;
  std::int64_t n = 0;
  // The first tuple of each run: one (content, style partner) pair, its snippet steps k = 0, 1, ...
  // in order (tuple i + 1 continues tuple i inside a run: ac of i + 1 is ac1 of i).
  std::vector<std::int64_t> run_begin;
};

Tensor to_tensor(const std::vector<float>& d, std::int64_t n, std::size_t dim) {
  // from_blob wants a mutable pointer; clone() copies before anything could write.
  return torch::from_blob(const_cast<float*>(d.data()), {n, static_cast<std::int64_t>(dim)}, torch::kFloat32).clone();
}

ActionTuples build_action_tuples(const nets::FloatModels& m, const std::vector<VideoEmbeddings>& vids,
                                 const TrainConfig& cfg, std::mt19937_64& rng) {
  // v of every video (its style feature), computed once by the float reference.
  std::vector<std::vector<float>> vfeat(vids.size(), std::vector<float>(kStyleFeature));
  auto ws = std::make_unique<fl::StyleWorkspace>();
  for (std::size_t i = 0; i < vids.size(); ++i) {
    std::array<float, kStyleClasses> p{};
    fl::style_forward(m.style, vids[i].fg.data(), vids[i].bg.data(), static_cast<std::size_t>(vids[i].steps), *ws,
                      vfeat[i].data(), p.data());
  }
  ActionTuples t;
  auto base = [](const std::string& n) { return n.substr(0, n.find('+')); };
  for (std::size_t c = 0; c < vids.size(); ++c) {
    const VideoEmbeddings& cv = vids[c];
    if (cv.steps < 2) continue;
    std::vector<std::size_t> partners;
    for (std::size_t s = 0; s < vids.size(); ++s) {
      if (s != c && vids[s].style == cv.style && vids[s].steps >= 2 && base(vids[s].name) != base(cv.name)) partners.push_back(s);
    }
    std::shuffle(partners.begin(), partners.end(), rng);
    if (partners.size() > static_cast<std::size_t>(cfg.action_partners)) partners.resize(static_cast<std::size_t>(cfg.action_partners));
    std::vector<float> cat_c(static_cast<std::size_t>(cv.steps) * 96);
    for (int k = 0; k < cv.steps; ++k) {
      std::copy_n(cv.fg.data() + static_cast<std::size_t>(k) * 32, 32, cat_c.data() + static_cast<std::size_t>(k) * 96);
      std::copy_n(cv.bg.data() + static_cast<std::size_t>(k) * 64, 64, cat_c.data() + static_cast<std::size_t>(k) * 96 + 32);
    }
    for (std::size_t s : partners) {
      const VideoEmbeddings& sv = vids[s];
      std::vector<float> cat_s(static_cast<std::size_t>(sv.steps) * 96);
      for (int k = 0; k < sv.steps; ++k) {
        std::copy_n(sv.fg.data() + static_cast<std::size_t>(k) * 32, 32, cat_s.data() + static_cast<std::size_t>(k) * 96);
        std::copy_n(sv.bg.data() + static_cast<std::size_t>(k) * 64, 64, cat_s.data() + static_cast<std::size_t>(k) * 96 + 32);
      }
      const std::vector<int> match = dtw_match(cat_c.data(), static_cast<std::size_t>(cv.steps), cat_s.data(),
                                               static_cast<std::size_t>(sv.steps), 96);
      t.run_begin.push_back(t.n);
      for (int k = 0; k + 1 < cv.steps; ++k) {
        const int j = std::min(match[static_cast<std::size_t>(k)], sv.steps - 2);
        const auto put = [](std::vector<float>& dst, const float* src, std::size_t n) { dst.insert(dst.end(), src, src + n); };
        put(t.v, vfeat[s].data(), kStyleFeature);
        put(t.fg, cv.fg.data() + static_cast<std::size_t>(k) * kFgEmbedding, kFgEmbedding);
        put(t.bg, cv.bg.data() + static_cast<std::size_t>(k) * kBgEmbedding, kBgEmbedding);
        put(t.ac, cv.action.data() + static_cast<std::size_t>(k) * kActionDim, kActionDim);
        put(t.ac1, cv.action.data() + static_cast<std::size_t>(k + 1) * kActionDim, kActionDim);
        put(t.as, sv.action.data() + static_cast<std::size_t>(j) * kActionDim, kActionDim);
        put(t.as1, sv.action.data() + static_cast<std::size_t>(j + 1) * kActionDim, kActionDim);
        ++t.n;
      }
    }
  }
  return t;
}

// Epochs of the action loss on the tuples d, continuing from the net's and the optimiser's state.
// `epoch0` and `total` only number the progress reports.
void fit_action(ActionNet& net, Adamax& opt, const ActionTuples& d, bool style_term, int epochs, const TrainConfig& cfg,
                std::mt19937_64& rng, const std::string& stage, const ProgressFn& progress, int epoch0, int total,
                double& final_loss) {
  const Tensor x = torch::cat({to_tensor(d.v, d.n, kStyleFeature), to_tensor(d.fg, d.n, kFgEmbedding),
                               to_tensor(d.bg, d.n, kBgEmbedding)}, 1);
  const Tensor ac = to_tensor(d.ac, d.n, kActionDim), ac1 = to_tensor(d.ac1, d.n, kActionDim);
  const Tensor as = to_tensor(d.as, d.n, kActionDim), as1 = to_tensor(d.as1, d.n, kActionDim);
  std::vector<std::int64_t> idx(static_cast<std::size_t>(d.n));
  std::iota(idx.begin(), idx.end(), 0);
  // Noise on the current action (training only): in flight a_t is the network's own previous
  // output and the measured s, not the ground truth, so the net must learn to correct an a_t that is
  // off from what the observation shows. Per component, a share of that component's spread.
  const Tensor noise_sd = cfg.action_input_noise > 0.0f ? torch::cat({ac, as}, 0).std(0, true, true) * cfg.action_input_noise
                                                        : torch::zeros({1, static_cast<std::int64_t>(kActionDim)});
  // Per-component weights of the error (1 each: the paper's plain norm). s changes by a few hundredths
  // per snippet while v's components change by tenths, so the norm hardly sees s.
  std::vector<float> wv(kActionDim, 1.0f);
  wv[kActionDim - 1] = cfg.action_s_weight;
  const Tensor weights = torch::from_blob(wv.data(), {1, static_cast<std::int64_t>(kActionDim)}, torch::kFloat32).clone();
  for (int ep = 1; ep <= epochs; ++ep) {
    std::shuffle(idx.begin(), idx.end(), rng);
    double sum = 0.0;
    int batches = 0;
    for (std::int64_t b0 = 0; b0 < d.n; b0 += cfg.action_batch) {
      const std::int64_t b1 = std::min<std::int64_t>(d.n, b0 + cfg.action_batch);
      Tensor bi = torch::from_blob(idx.data() + b0, {b1 - b0}, torch::kInt64).clone();
      Tensor ctx = net->context(x.index_select(0, bi));
      // Paper Eq. 5: ||f(a_t^c, v, o_t^c) - a_{t+1}^c|| + lambda ||f(a_t'^s, v, o_t^c) - a_{t'+1}^s||
      // (Euclidean norms; Duan et al.: the first term only).
      const auto noisy = [&](const Tensor& a) {
        return cfg.action_input_noise > 0.0f ? a + torch::randn_like(a) * noise_sd : a;
      };
      Tensor loss = (weights * (net->next(ctx, noisy(ac.index_select(0, bi))) - ac1.index_select(0, bi))).norm(2, {1}).mean();
      if (style_term) {
        loss = loss + cfg.lambda_style *
                          (weights * (net->next(ctx, noisy(as.index_select(0, bi))) - as1.index_select(0, bi))).norm(2, {1}).mean();
      }
      opt.zero_grad();
      loss.backward();
      opt.step();
      sum += loss.item<double>();
      ++batches;
    }
    final_loss = sum / std::max(1, batches);
    if (progress) progress(stage, epoch0 + ep, total, final_loss);
  }
}

// Data as Demonstrator (Venkatraman, Hebert and Bagnell, AAAI 2015), TRN-007: in flight a_t is the
// network's own previous output (its w and v; s is the tracked box), so a small bias in one step's
// change is fed back and grows over a segment. Each round rolls the current net out along every
// run of training tuples as the flight would (the run's true a_0, then feed_back_action of each
// prediction: rollout.hpp), and pairs every rolled-out a_k with the true a_{k+1}: the next fit then
// teaches the net to steer back from where its own errors put it.
// The style term keeps the partner's true actions (its tuples are the DTW-matched demo steps).
ActionTuples rollout_tuples(ActionNet& net, const ActionTuples& d) {
  torch::NoGradGuard ng;
  ActionTuples r;
  if (d.n == 0) return r;
  const Tensor x = torch::cat({to_tensor(d.v, d.n, kStyleFeature), to_tensor(d.fg, d.n, kFgEmbedding),
                               to_tensor(d.bg, d.n, kBgEmbedding)}, 1);
  const Tensor ctx = net->context(x);
  std::vector<float> ahat(d.ac);  // a_k as the rollout sees it; a run's first step is the truth
  const std::size_t runs = d.run_begin.size();
  std::vector<std::int64_t> run_end(runs);
  std::int64_t longest = 0;
  for (std::size_t r_i = 0; r_i < runs; ++r_i) {
    run_end[r_i] = r_i + 1 < runs ? d.run_begin[r_i + 1] : d.n;
    longest = std::max(longest, run_end[r_i] - d.run_begin[r_i]);
  }
  for (std::int64_t k = 0; k + 1 < longest; ++k) {
    // Every run with a step k + 1: predict a_{k+1} from the rolled-out a_k, all runs in one batch.
    std::vector<std::int64_t> rows;
    for (std::size_t r_i = 0; r_i < runs; ++r_i) {
      if (d.run_begin[r_i] + k + 1 < run_end[r_i]) rows.push_back(d.run_begin[r_i] + k);
    }
    if (rows.empty()) break;
    const std::int64_t m = static_cast<std::int64_t>(rows.size());
    const Tensor ri = torch::from_blob(rows.data(), {m}, torch::kInt64).clone();
    Tensor a = torch::empty({m, static_cast<std::int64_t>(kActionDim)}, torch::kFloat32);
    for (std::int64_t j = 0; j < m; ++j) {
      std::memcpy(a.data_ptr<float>() + j * static_cast<std::int64_t>(kActionDim),
                  ahat.data() + static_cast<std::size_t>(rows[static_cast<std::size_t>(j)]) * kActionDim, kActionDim * sizeof(float));
    }
    const Tensor pred = net->next(ctx.index_select(0, ri), a).contiguous();
    const float* p = pred.data_ptr<float>();
    for (std::int64_t j = 0; j < m; ++j) {
      const std::size_t next_row = static_cast<std::size_t>(rows[static_cast<std::size_t>(j)] + 1);
      // s stays the truth: in flight it is observed (the tracked box), not fed back.
      feed_back_action(p + j * static_cast<std::int64_t>(kActionDim), d.ac[next_row * kActionDim + 6],
                       ahat.data() + next_row * kActionDim);
    }
  }
  const auto put = [](std::vector<float>& dst, const std::vector<float>& src, std::int64_t i, std::size_t n) {
    dst.insert(dst.end(), src.begin() + i * static_cast<std::int64_t>(n), src.begin() + (i + 1) * static_cast<std::int64_t>(n));
  };
  for (std::size_t r_i = 0; r_i < runs; ++r_i) {
    // Step 0 is the true a_0, already a tuple of d.
    for (std::int64_t i = d.run_begin[r_i] + 1; i < run_end[r_i]; ++i) {
      put(r.v, d.v, i, kStyleFeature);
      put(r.fg, d.fg, i, kFgEmbedding);
      put(r.bg, d.bg, i, kBgEmbedding);
      put(r.ac, ahat, i, kActionDim);
      put(r.ac1, d.ac1, i, kActionDim);
      put(r.as, d.as, i, kActionDim);
      put(r.as1, d.as1, i, kActionDim);
      ++r.n;
    }
  }
  return r;
}

void append_tuples(ActionTuples& dst, const ActionTuples& src) {
  const auto cat = [](std::vector<float>& a, const std::vector<float>& b) { a.insert(a.end(), b.begin(), b.end()); };
  cat(dst.v, src.v);
  cat(dst.fg, src.fg);
  cat(dst.bg, src.bg);
  cat(dst.ac, src.ac);
  cat(dst.ac1, src.ac1);
  cat(dst.as, src.as);
  cat(dst.as1, src.as1);
  dst.n += src.n;
}

// The action network: cfg.action_epochs on the teacher-forced tuples, then cfg.action_rollout_rounds
// rounds of Data as Demonstrator, each adding one rollout's tuples and fitting
// cfg.action_rollout_epochs more epochs on the aggregate (the teacher-forced tuples stay in it).
ActionNet train_action(const ActionTuples& base, bool style_term, const TrainConfig& cfg, std::mt19937_64& rng,
                       const std::string& stage, const ProgressFn& progress, double& final_loss) {
  ActionNet net;
  Adamax opt(net->parameters(), cfg.lr);
  const int total = cfg.action_epochs + cfg.action_rollout_rounds * cfg.action_rollout_epochs;
  ActionTuples d = base;
  fit_action(net, opt, d, style_term, cfg.action_epochs, cfg, rng, stage, progress, 0, total, final_loss);
  for (int round = 0; round < cfg.action_rollout_rounds; ++round) {
    append_tuples(d, rollout_tuples(net, base));
    fit_action(net, opt, d, style_term, cfg.action_rollout_epochs, cfg, rng, stage, progress,
               cfg.action_epochs + round * cfg.action_rollout_epochs, total, final_loss);
  }
  return net;
}

void export_style(StyleNet& n, nets::FloatModels& m, StyleKind kind) {
  switch (kind) {
    case StyleKind::kAtt: {
      export_lstm(n->fg, m.style.fg);
      export_lstm(n->bg, m.style.bg);
      copy_out(n->att_fg->weight, m.style.fg_attention.w);
      copy_out(n->att_bg->weight, m.style.bg_attention.w);
      m.style.fg_attention.b = n->att_fg->bias.item<float>();
      m.style.bg_attention.b = n->att_bg->bias.item<float>();
      export_linear(n->cls, m.style.classifier);
      break;
    }
    case StyleKind::kFgOnly:
      export_lstm(n->fg, m.fg_only.lstm);
      export_linear(n->cls, m.fg_only.fc);
      break;
    case StyleKind::kBgOnly:
      export_lstm(n->bg, m.bg_only.lstm);
      export_linear(n->cls, m.bg_only.fc);
      break;
    case StyleKind::kFgBg:
      export_lstm(n->fg, m.fg_bg.fg);
      export_lstm(n->bg, m.fg_bg.bg);
      export_linear(n->cls, m.fg_bg.fc);
      break;
  }
}

}  // namespace

double fit_scratch_action(const ScratchTuples& t, const ScratchConfig& cfg, fl::ActionNetwork& out, double& initial_loss) {
  if (t.n < 1 || t.v.size() != kStyleFeature) throw std::runtime_error("scratch: no training tuples");
  torch::set_num_threads(std::max(1, cfg.threads));
  torch::manual_seed(cfg.seed);  // the random initial weights (libtorch's default Linear init)
  ActionNet net;
  Adamax opt(net->parameters(), cfg.lr);
  const std::int64_t n = t.n;
  std::vector<float> v(t.v), fg(t.fg), bg(t.bg), a(t.a), a1(t.a1);
  const Tensor vt = to_tensor(v, 1, kStyleFeature).expand({n, static_cast<std::int64_t>(kStyleFeature)});
  const Tensor x = torch::cat({vt, to_tensor(fg, n, kFgEmbedding), to_tensor(bg, n, kBgEmbedding)}, 1);
  const Tensor at = to_tensor(a, n, kActionDim), at1 = to_tensor(a1, n, kActionDim);
  // Full batch (a segment has tens of tuples): no shuffling, so the seed alone decides the result.
  double loss_v = 0.0;
  for (int step = 0; step <= cfg.steps; ++step) {
    Tensor loss = (net->next(net->context(x), at) - at1).norm(2, {1}).mean();
    loss_v = loss.item<double>();
    if (step == 0) initial_loss = loss_v;
    if (step == cfg.steps) break;  // the loss of the weights exported
    opt.zero_grad();
    loss.backward();
    opt.step();
  }
  export_action(net, out);
  return loss_v;
}

TrainConfig tiny_config(std::uint64_t seed) {
  TrainConfig c;
  c.seed = seed;
  c.ae_epochs = 3;
  c.style_epochs = 8;
  c.action_epochs = 3;
  c.action_rollout_rounds = 1;
  c.action_rollout_epochs = 1;
  c.action_partners = 2;
  return c;
}

namespace {

void run_stage(TrainReport& report, const std::string& name, int epochs, const std::function<double()>& fn) {
  const auto t0 = std::chrono::steady_clock::now();
  const double loss = fn();
  report.stages.push_back(StageLog{name, epochs, loss, seconds_since(t0)});
}

void count_training_set(const std::vector<ClipFeatures>& train, TrainReport& report) {
  report.train_videos = static_cast<int>(train.size() * 2);  // with the flips
  report.train_snippets = 0;
  for (const ClipFeatures& c : train) report.train_snippets += 2 * c.snippets();
  if (report.train_snippets == 0) throw std::runtime_error("train: no snippets (clips shorter than 8 frames)");
}

// The two action networks (proposed loss, Duan et al.'s) from the training videos' embeddings. The
// stage seeds its own generators from cfg.seed, so retrain_actions() on a full run's encoders and
// style network makes the same action nets as that run.
void train_action_stages(nets::FloatModels& m, const std::vector<VideoEmbeddings>& vids, const TrainConfig& cfg,
                         TrainReport& report, const ProgressFn& progress) {
  constexpr std::uint64_t kActionStageSeed = 0x41c7104e5eedULL;
  torch::manual_seed(cfg.seed ^ kActionStageSeed);
  std::mt19937_64 rng(cfg.seed ^ kActionStageSeed);
  const ActionTuples tuples = build_action_tuples(m, vids, cfg, rng);
  report.action_tuples = static_cast<int>(tuples.n);
  if (tuples.n == 0) throw std::runtime_error("train: no action tuples (each style needs two training clips)");
  const int epochs = cfg.action_epochs + cfg.action_rollout_rounds * cfg.action_rollout_epochs;
  run_stage(report, "action proposed", epochs, [&] {
    double loss = 0.0;
    ActionNet n = train_action(tuples, true, cfg, rng, "action proposed", progress, loss);
    export_action(n, m.action);
    return loss;
  });
  run_stage(report, "action Duan", epochs, [&] {
    double loss = 0.0;
    ActionNet n = train_action(tuples, false, cfg, rng, "action Duan", progress, loss);
    export_action(n, m.action_duan);
    return loss;
  });
}

}  // namespace

std::unique_ptr<nets::FloatModels> train_all(const std::vector<ClipFeatures>& train, const TrainConfig& cfg,
                                             TrainReport& report, const ProgressFn& progress) {
  const auto t_all = std::chrono::steady_clock::now();
  torch::set_num_threads(std::max(1, cfg.threads));
  torch::manual_seed(cfg.seed);
  std::mt19937_64 rng(cfg.seed);
  auto m = std::make_unique<nets::FloatModels>();

  count_training_set(train, report);
  std::vector<ClipFeatures> aug;
  aug.reserve(train.size() * 2);
  for (const ClipFeatures& c : train) {
    aug.push_back(c);
    aug.push_back(features::flip_horizontal(c));
  }
  auto stage = [&](const std::string& name, int epochs, auto&& fn) { run_stage(report, name, epochs, fn); };
  stage("fg_autoencoder", cfg.ae_epochs,
        [&] { return train_autoencoder(snippet_tensor(aug, false), cfg, rng, m->fg_enc, "fg_autoencoder", progress); });
  stage("bg_autoencoder", cfg.ae_epochs,
        [&] { return train_autoencoder(snippet_tensor(aug, true), cfg, rng, m->bg_enc, "bg_autoencoder", progress); });

  const std::vector<VideoEmbeddings> vids = embed_all(*m, train, true, cfg.threads);
  const std::pair<StyleKind, const char*> kinds[] = {{StyleKind::kAtt, "style FG+BG+Att"},
                                                     {StyleKind::kFgOnly, "style FG-only"},
                                                     {StyleKind::kBgOnly, "style BG-only"},
                                                     {StyleKind::kFgBg, "style FG+BG"}};
  for (const auto& [kind, name] : kinds) {
    stage(name, cfg.style_epochs, [&] {
      double loss = 0.0;
      StyleNet n = train_style(kind, vids, cfg, rng, name, progress, loss);
      export_style(n, *m, kind);
      return loss;
    });
  }

  train_action_stages(*m, vids, cfg, report, progress);
  report.wall_s = seconds_since(t_all);
  return m;
}

std::unique_ptr<nets::FloatModels> retrain_actions(const std::vector<ClipFeatures>& train, const nets::FloatModels& from,
                                                   const TrainConfig& cfg, TrainReport& report, const ProgressFn& progress) {
  const auto t_all = std::chrono::steady_clock::now();
  torch::set_num_threads(std::max(1, cfg.threads));
  auto m = std::make_unique<nets::FloatModels>(from);
  count_training_set(train, report);
  const std::vector<VideoEmbeddings> vids = embed_all(*m, train, true, cfg.threads);
  train_action_stages(*m, vids, cfg, report, progress);
  report.wall_s = seconds_since(t_all);
  return m;
}

double ParityResult::max() const {
  return std::max({fg_encoder, bg_encoder, style_probs, style_feature, action, baselines});
}

ParityResult torch_parity(const nets::FloatModels& m, const std::vector<ClipFeatures>& clips, int max_videos) {
  torch::NoGradGuard ng;
  ParityResult r;
  tnn::LSTM fg_enc = make_lstm(6, 32), bg_enc = make_lstm(128, 64);
  import_lstm(m.fg_enc, fg_enc);
  import_lstm(m.bg_enc, bg_enc);
  StyleNet att(StyleKind::kAtt), fgo(StyleKind::kFgOnly), bgo(StyleKind::kBgOnly), fgbg(StyleKind::kFgBg);
  import_lstm(m.style.fg, att->fg);
  import_lstm(m.style.bg, att->bg);
  copy_in(m.style.fg_attention.w, att->att_fg->weight);
  copy_in(m.style.bg_attention.w, att->att_bg->weight);
  att->att_fg->bias.fill_(m.style.fg_attention.b);
  att->att_bg->bias.fill_(m.style.bg_attention.b);
  import_linear(m.style.classifier, att->cls);
  import_lstm(m.fg_only.lstm, fgo->fg);
  import_linear(m.fg_only.fc, fgo->cls);
  import_lstm(m.bg_only.lstm, bgo->bg);
  import_linear(m.bg_only.fc, bgo->cls);
  import_lstm(m.fg_bg.fg, fgbg->fg);
  import_lstm(m.fg_bg.bg, fgbg->bg);
  import_linear(m.fg_bg.fc, fgbg->cls);
  ActionNet act;
  import_action(m.action, act);
  for (StyleNet* n : {&att, &fgo, &bgo, &fgbg}) (*n)->eval();
  act->eval();
  auto ws = std::make_unique<fl::StyleWorkspace>();
  auto maxdiff = [](const Tensor& a, const float* b) {
    const Tensor c = a.contiguous();
    const float* p = c.data_ptr<float>();
    double d = 0.0;
    for (std::int64_t i = 0; i < c.numel(); ++i) d = std::max(d, std::fabs(static_cast<double>(p[i]) - b[i]));
    return d;
  };
  for (const ClipFeatures& c : clips) {
    if (r.videos >= max_videos) break;
    const int t = c.snippets();
    if (t < 1) continue;
    ++r.videos;
    const VideoEmbeddings e = embed_video(m, c);
    // Encoders: libtorch on the raw snippets against the float reference's embeddings.
    std::vector<ClipFeatures> one{c};
    Tensor fgx = snippet_tensor(one, false), bgx = snippet_tensor(one, true);
    Tensor hf = std::get<0>(std::get<1>(fg_enc->forward(fgx)))[0];
    Tensor hb = std::get<0>(std::get<1>(bg_enc->forward(bgx)))[0];
    r.fg_encoder = std::max(r.fg_encoder, maxdiff(hf, e.fg.data()));
    r.bg_encoder = std::max(r.bg_encoder, maxdiff(hb, e.bg.data()));
    // Style networks on the float reference's embeddings (so each net is compared on its own).
    std::vector<std::int64_t> pick{0};
    std::vector<std::pair<int, int>> ranges{{0, t}};
    std::vector<VideoEmbeddings> vv{e};
    StyleBatch sb = make_style_batch(vv, pick, ranges, {LeadIn{}});
    std::array<float, kStyleFeature> v{};
    std::array<float, kStyleClasses> p{};
    fl::style_forward(m.style, e.fg.data(), e.bg.data(), static_cast<std::size_t>(t), *ws, v.data(), p.data());
    {
      Tensor bf, bb;
      Tensor probs = torch::softmax(att->forward(sb.fg, sb.bg, sb.mask, sb.len, &bf, &bb), 1);
      r.style_probs = std::max(r.style_probs, maxdiff(probs, p.data()));
      Tensor cf = std::get<0>(att->fg->forward(sb.fg)), cb = std::get<0>(att->bg->forward(sb.bg));
      Tensor vt = torch::cat({StyleNetImpl::pool(cf, att->att_fg, sb.mask, bf), StyleNetImpl::pool(cb, att->att_bg, sb.mask, bb)}, 1);
      r.style_feature = std::max(r.style_feature, maxdiff(vt, v.data()));
    }
    StyleNet* bl[3] = {&fgo, &bgo, &fgbg};
    const nets::Baseline kinds[3] = {nets::Baseline::kFgOnly, nets::Baseline::kBgOnly, nets::Baseline::kFgBg};
    for (int k = 0; k < 3; ++k) {
      std::array<float, kStyleClasses> pb{};
      nets::baseline_forward(m, kinds[k], e.fg.data(), e.bg.data(), static_cast<std::size_t>(t), *ws, pb.data());
      Tensor probs = torch::softmax((*bl[k])->forward(sb.fg, sb.bg, sb.mask, sb.len, nullptr, nullptr), 1);
      r.baselines = std::max(r.baselines, maxdiff(probs, pb.data()));
    }
    // Action network on every snippet of the clip with its own style feature.
    for (int k = 0; k < t; ++k) {
      std::array<float, kContextDim> ctx{};
      std::array<float, kActionDim> a1{};
      fl::action_context(m.action, v.data(), e.fg.data() + static_cast<std::size_t>(k) * 32,
                         e.bg.data() + static_cast<std::size_t>(k) * 64, ctx.data());
      fl::action_next(m.action, ctx.data(), e.action.data() + static_cast<std::size_t>(k) * 7, a1.data());
      std::vector<float> in(kContextIn);
      std::copy_n(v.data(), 96, in.data());
      std::copy_n(e.fg.data() + static_cast<std::size_t>(k) * 32, 32, in.data() + 96);
      std::copy_n(e.bg.data() + static_cast<std::size_t>(k) * 64, 64, in.data() + 128);
      std::vector<float> a(e.action.begin() + k * 7, e.action.begin() + k * 7 + 7);
      Tensor xt = torch::from_blob(in.data(), {1, 192}, torch::kFloat32);
      Tensor at = torch::from_blob(a.data(), {1, 7}, torch::kFloat32);
      Tensor out = act->next(act->context(xt), at);
      r.action = std::max(r.action, maxdiff(out, a1.data()));
    }
  }
  return r;
}

}  // namespace imitfilm::models::trainer
