// SPDX-License-Identifier: MIT
#include "dgap/baselines/nn_layers.hpp"

#include <gtest/gtest.h>

#include <random>
#include <tuple>
#include <vector>

namespace dgap::baselines::nn {
namespace {

TensorSet Set(const std::string& prefix, std::vector<int> shape, std::vector<float> w,
              std::vector<float> b) {
  const int out = shape.front();
  return {{prefix + ".weight", std::move(shape), std::move(w)},
          {prefix + ".bias", {out}, std::move(b)}};
}

TEST(NnLayersTest, LinearIsWeightsTimesInputPlusBias) {
  const Linear fc(Set("fc", {2, 3}, {1, 2, 3, -1, 0, 1}, {0.5f, -0.5f}), "fc", 3, 2);
  const float x[3] = {1, 2, 3};
  float y[2];
  fc.Apply(x, y);
  EXPECT_FLOAT_EQ(y[0], 14.5f);
  EXPECT_FLOAT_EQ(y[1], 1.5f);
}

TEST(NnLayersTest, Conv1dWrapsAroundTheScan) {
  const float x[4] = {1, 2, 3, 4};
  const Conv1dCircular c1(Set("c", {1, 1, 3}, {1, 2, 3}, {0.5f}), "c", 1, 1, 3, 1, 1, 4);
  ASSERT_EQ(c1.out_length(), 4);
  float y[4];
  c1.Apply(x, y);
  // y[t] = x[t−1] + 2 x[t] + 3 x[t+1] + 0.5, indices modulo 4.
  EXPECT_FLOAT_EQ(y[0], 12.5f);
  EXPECT_FLOAT_EQ(y[1], 14.5f);
  EXPECT_FLOAT_EQ(y[2], 20.5f);
  EXPECT_FLOAT_EQ(y[3], 14.5f);
  const Conv1dCircular c2(Set("c", {1, 1, 3}, {1, 2, 3}, {0.5f}), "c", 1, 1, 3, 2, 1, 4);
  ASSERT_EQ(c2.out_length(), 2);
  c2.Apply(x, y);
  EXPECT_FLOAT_EQ(y[0], 12.5f);
  EXPECT_FLOAT_EQ(y[1], 20.5f);
}

TEST(NnLayersTest, Conv2dPadsWithZerosAndStrides) {
  const float x[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  const std::vector<float> ones(9, 1.0f);
  const Conv2d s1(Set("c", {1, 1, 3, 3}, ones, {0.0f}), "c", 1, 1, 3, 1, 1, 3);
  float y[9];
  s1.Apply(x, y);
  EXPECT_FLOAT_EQ(y[0], 12.0f);  // 1 + 2 + 4 + 5
  EXPECT_FLOAT_EQ(y[4], 45.0f);
  EXPECT_FLOAT_EQ(y[8], 28.0f);  // 5 + 6 + 8 + 9
  const Conv2d s2(Set("c", {1, 1, 3, 3}, ones, {1.0f}), "c", 1, 1, 3, 2, 1, 3);
  ASSERT_EQ(s2.out_side(), 2);
  s2.Apply(x, y);
  EXPECT_FLOAT_EQ(y[0], 13.0f);
  EXPECT_FLOAT_EQ(y[1], 17.0f);  // 2 + 3 + 5 + 6 + 1
  EXPECT_FLOAT_EQ(y[2], 25.0f);  // 4 + 5 + 7 + 8 + 1
  EXPECT_FLOAT_EQ(y[3], 29.0f);
}

TEST(NnLayersTest, Conv2dMixesChannels) {
  // Two input channels, a 1×1 kernel: y = 2 x0 − x1 + 0.25.
  const float x[8] = {1, 2, 3, 4, 10, 20, 30, 40};
  const Conv2d c(Set("c", {1, 2, 1, 1}, {2, -1}, {0.25f}), "c", 2, 1, 1, 1, 0, 2);
  float y[4];
  c.Apply(x, y);
  EXPECT_FLOAT_EQ(y[0], -7.75f);
  EXPECT_FLOAT_EQ(y[3], -31.75f);
}

TEST(NnLayersTest, AWrongShapeOrAMissingTensorNamesTheTensor) {
  const TensorSet set = Set("fc", {2, 3}, std::vector<float>(6), {0, 0});
  try {
    Linear(set, "fc", 2, 3);
    FAIL();
  } catch (const WeightsError& e) {
    EXPECT_EQ(e.tensor(), "fc.weight");
    EXPECT_NE(std::string(e.what()).find("[2, 3]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Linear(set, "head", 3, 2), WeightsError);
  try {
    RequireAllUsed(set, {"fc.weight"});
    FAIL();
  } catch (const WeightsError& e) {
    EXPECT_EQ(e.tensor(), "fc.bias");
  }
}

TEST(NnLayersTest, ActivationsAndAdd) {
  std::vector<float> x = {-1.0f, 0.5f};
  const std::vector<float> y = {2.0f, 2.0f};
  Add(x, y);
  EXPECT_FLOAT_EQ(x[0], 1.0f);
  Relu(x);
  EXPECT_FLOAT_EQ(x[1], 2.5f);
  std::vector<float> z = {-1.0f, 0.0f};
  Relu(z);
  EXPECT_FLOAT_EQ(z[0], 0.0f);
  Tanh(x);
  EXPECT_NEAR(x[0], 0.7615942f, 1e-6);
}

// The layers' loops are arranged for vectorisation (axpy rows, pixel-major convolution); each
// output must still be the plain definition's sum, in its order, bit for bit.
std::vector<float> Random(std::size_t n, std::mt19937* rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> v(n);
  for (float& f : v) f = u(*rng);
  return v;
}

TEST(NnLayersTest, LayersSumInTheDefinitionsOrderExactly) {
  std::mt19937 rng(7);
  {
    const int in = 37, out = 13;
    const std::vector<float> w = Random(in * out, &rng), b = Random(out, &rng),
                             x = Random(in, &rng);
    const Linear fc(Set("fc", {out, in}, w, b), "fc", in, out);
    std::vector<float> y(out);
    fc.Apply(x.data(), y.data());
    for (int o = 0; o < out; ++o) {
      float sum = 0.0f;
      for (int i = 0; i < in; ++i) sum += w[o * in + i] * x[i];
      EXPECT_EQ(y[o], sum + b[o]) << o;
    }
  }
  for (const int stride : {1, 2}) {
    const int cin = 3, cout = 5, k = 5, pad = 2, len = 22;
    const std::vector<float> w = Random(cout * cin * k, &rng), b = Random(cout, &rng),
                             x = Random(cin * len, &rng);
    const Conv1dCircular conv(Set("c", {cout, cin, k}, w, b), "c", cin, cout, k, stride, pad, len);
    std::vector<float> y(conv.out_size());
    conv.Apply(x.data(), y.data());
    const int n = conv.out_length();
    for (int o = 0; o < cout; ++o) {
      for (int t = 0; t < n; ++t) {
        float sum = b[o];
        for (int c = 0; c < cin; ++c) {
          for (int j = 0; j < k; ++j) {
            const int s = ((t * stride + j - pad) % len + len) % len;
            sum += w[(o * cin + c) * k + j] * x[c * len + s];
          }
        }
        EXPECT_EQ(y[o * n + t], sum) << stride << " " << o << " " << t;
      }
    }
  }
  for (const auto& [k, stride, pad] : {std::tuple{3, 1, 1}, {3, 2, 1}, {1, 2, 0}, {1, 1, 0}}) {
    const int cin = 4, cout = 6, size = 9;
    const std::vector<float> w = Random(cout * cin * k * k, &rng), b = Random(cout, &rng),
                             x = Random(cin * size * size, &rng);
    const Conv2d conv(Set("c", {cout, cin, k, k}, w, b), "c", cin, cout, k, stride, pad, size);
    std::vector<float> y(conv.out_size());
    conv.Apply(x.data(), y.data());
    const int m = conv.out_side();
    for (int o = 0; o < cout; ++o) {
      for (int r = 0; r < m; ++r) {
        for (int q = 0; q < m; ++q) {
          float sum = b[o];
          for (int c = 0; c < cin; ++c) {
            for (int ky = 0; ky < k; ++ky) {
              for (int kx = 0; kx < k; ++kx) {
                const int row = r * stride + ky - pad, col = q * stride + kx - pad;
                if (row < 0 || row >= size || col < 0 || col >= size) continue;
                sum += w[((o * cin + c) * k + ky) * k + kx] * x[(c * size + row) * size + col];
              }
            }
          }
          EXPECT_EQ(y[(o * m + r) * m + q], sum) << k << stride << " " << o << " " << r << q;
        }
      }
    }
  }
}

}  // namespace
}  // namespace dgap::baselines::nn
