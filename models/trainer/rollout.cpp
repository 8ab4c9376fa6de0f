#include "models/trainer/rollout.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace imitfilm::models::trainer {

void feed_back_action(const float* p, float observed_s, float* a) {
  for (std::size_t i = 0; i < 3; ++i) a[i] = std::isfinite(p[i]) ? std::clamp(p[i], -3.0f, 3.0f) : 0.0f;
  double vn = 0.0;
  for (std::size_t i = 3; i < 6; ++i) vn += std::isfinite(p[i]) ? static_cast<double>(p[i]) * p[i] : 0.0;
  const float scale = std::isfinite(vn) && vn > 1.0 ? static_cast<float>(1.0 / std::sqrt(vn)) : 1.0f;
  for (std::size_t i = 3; i < 6; ++i) a[i] = std::isfinite(p[i]) ? p[i] * scale : 0.0f;
  a[6] = observed_s;
}

void rollout_actions(const fl::ActionNetwork& net, const float* v, const VideoEmbeddings& c,
                     const std::function<void(int, const float*)>& visit) {
  if (c.steps < 2 || c.action.size() < static_cast<std::size_t>(c.steps) * kActionDim) return;
  std::array<float, kActionDim> a{}, next{};
  std::copy_n(c.action.data(), kActionDim, a.data());
  std::array<float, kContextDim> ctx{};
  for (int k = 0; k + 1 < c.steps; ++k) {  // bounded by the clip's snippets
    const std::size_t kk = static_cast<std::size_t>(k);
    fl::action_context(net, v, c.fg.data() + kk * kFgEmbedding, c.bg.data() + kk * kBgEmbedding, ctx.data());
    fl::action_next(net, ctx.data(), a.data(), next.data());
    visit(k, next.data());
    feed_back_action(next.data(), c.action[(kk + 1) * kActionDim + 6], a.data());
  }
}

}  // namespace imitfilm::models::trainer
