// SPDX-License-Identifier: MIT
#include "dgap/baselines/learned_policies.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace dgap::baselines {

namespace {

constexpr int kHead = 32;             ///< trail's 1×1 head conv channels
constexpr int kFlat = kHead * 4 * 4;  ///< its flattened 4×4 map

std::vector<std::string> Names(std::initializer_list<const char*> prefixes) {
  std::vector<std::string> names;
  for (const char* p : prefixes) {
    names.push_back(std::string(p) + ".weight");
    names.push_back(std::string(p) + ".bias");
  }
  return names;
}

}  // namespace

RlcaPolicy::RlcaPolicy(const nn::TensorSet& w)
    : conv1_(w, "trunk.conv1", RlcaLayout::kFrames, 32, 5, 2, 2, RlcaLayout::kBeams),
      conv2_(w, "trunk.conv2", 32, 32, 3, 2, 1, conv1_.out_length()),
      fc1_(w, "trunk.fc1", conv2_.out_size(), 256),
      fc2_(w, "trunk.fc2", 256 + RlcaLayout::kExtra, 128),
      mu_(w, "mu", 128, 2),
      h1_(static_cast<std::size_t>(conv1_.out_size())),
      h2_(static_cast<std::size_t>(conv2_.out_size())),
      h3_(256 + RlcaLayout::kExtra),
      h4_(128) {
  nn::RequireAllUsed(w, Names({"trunk.conv1", "trunk.conv2", "trunk.fc1", "trunk.fc2", "mu"}));
}

Eigen::Vector2f RlcaPolicy::Act(std::span<const float> x) {
  assert(x.size() == static_cast<std::size_t>(RlcaLayout::kSize));
  conv1_.Apply(x.data(), h1_.data());
  nn::Relu(h1_);
  conv2_.Apply(h1_.data(), h2_.data());
  nn::Relu(h2_);
  fc1_.Apply(h2_.data(), h3_.data());
  nn::Relu(std::span<float>(h3_).first(256));
  const float* extra = x.data() + RlcaLayout::kFrames * RlcaLayout::kBeams;
  std::copy(extra, extra + RlcaLayout::kExtra, h3_.begin() + 256);
  fc2_.Apply(h3_.data(), h4_.data());
  nn::Relu(h4_);
  float out[2];
  mu_.Apply(h4_.data(), out);
  return {std::tanh(out[0]), std::tanh(out[1])};
}

void TrailPolicy::Bottleneck::Apply(const float* x, float* y, float* t1, float* t2,
                                    float* t3) const {
  a.Apply(x, t1);
  nn::Relu({t1, static_cast<std::size_t>(a.out_size())});
  b.Apply(t1, t2);
  nn::Relu({t2, static_cast<std::size_t>(b.out_size())});
  c.Apply(t2, y);
  skip.Apply(x, t3);
  const std::size_t n = static_cast<std::size_t>(c.out_size());
  nn::Add({y, n}, {t3, n});
  nn::Relu({y, n});
}

TrailPolicy::TrailPolicy(const nn::TensorSet& w)
    : stem_(w, "stem", 3, 16, 3, 2, 1, TrailLayout::kGrid),
      l1_{nn::Conv2d(w, "l1.a", 16, 8, 1, 1, 0, 16), nn::Conv2d(w, "l1.b", 8, 8, 3, 1, 1, 16),
          nn::Conv2d(w, "l1.c", 8, 32, 1, 1, 0, 16), nn::Conv2d(w, "l1.skip", 16, 32, 1, 1, 0, 16)},
      l2_{nn::Conv2d(w, "l2.a", 32, 16, 1, 1, 0, 16), nn::Conv2d(w, "l2.b", 16, 16, 3, 2, 1, 16),
          nn::Conv2d(w, "l2.c", 16, 64, 1, 1, 0, 8), nn::Conv2d(w, "l2.skip", 32, 64, 1, 2, 0, 16)},
      l3_{nn::Conv2d(w, "l3.a", 64, 32, 1, 1, 0, 8), nn::Conv2d(w, "l3.b", 32, 32, 3, 2, 1, 8),
          nn::Conv2d(w, "l3.c", 32, 128, 1, 1, 0, 4),
          nn::Conv2d(w, "l3.skip", 64, 128, 1, 2, 0, 8)},
      head_(w, "head", 128, kHead, 1, 1, 0, 4),
      fc_(w, "fc", kFlat + 2, 256),
      pi1_(w, "pi1", 256, 256),
      pi2_(w, "pi2", 256, 2),
      s0_(16 * 16 * 16),
      s1_(32 * 16 * 16),
      s2_(64 * 8 * 8),
      s3_(128 * 4 * 4),
      t1_(16 * 16 * 16),
      t2_(16 * 16 * 16),
      t3_(32 * 16 * 16),
      flat_(kFlat + 2),
      f_(256),
      p_(256) {
  nn::RequireAllUsed(
      w, Names({"stem", "l1.a", "l1.b", "l1.c", "l1.skip", "l2.a", "l2.b", "l2.c", "l2.skip",
                "l3.a", "l3.b", "l3.c", "l3.skip", "head", "fc", "pi1", "pi2"}));
}

Eigen::Vector2f TrailPolicy::Act(std::span<const float> x) {
  assert(x.size() == static_cast<std::size_t>(TrailLayout::kSize));
  stem_.Apply(x.data(), s0_.data());
  nn::Relu(s0_);
  l1_.Apply(s0_.data(), s1_.data(), t1_.data(), t2_.data(), t3_.data());
  l2_.Apply(s1_.data(), s2_.data(), t1_.data(), t2_.data(), t3_.data());
  l3_.Apply(s2_.data(), s3_.data(), t1_.data(), t2_.data(), t3_.data());
  // The head's output (kHead channels × 4 × 4, channel-major) is the flattened map itself.
  head_.Apply(s3_.data(), flat_.data());
  nn::Relu(std::span<float>(flat_).first(kFlat));
  flat_[kFlat] = x[TrailLayout::kMapSize];
  flat_[kFlat + 1] = x[TrailLayout::kMapSize + 1];
  fc_.Apply(flat_.data(), f_.data());
  nn::Relu(f_);
  pi1_.Apply(f_.data(), p_.data());
  nn::Tanh(p_);
  float out[2];
  pi2_.Apply(p_.data(), out);
  return {std::tanh(out[0]), std::tanh(out[1])};
}

}  // namespace dgap::baselines
