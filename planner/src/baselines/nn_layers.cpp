// SPDX-License-Identifier: MIT
#include "dgap/baselines/nn_layers.hpp"

#include <algorithm>
#include <cmath>

namespace dgap::baselines::nn {

namespace {

std::string ShapeString(const std::vector<int>& shape) {
  std::string s = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

}  // namespace

std::vector<float> Take(const TensorSet& set, const std::string& name,
                        const std::vector<int>& shape) {
  for (const Tensor& t : set) {
    if (t.name != name) continue;
    if (t.shape != shape) {
      throw WeightsError(
          name, "has shape " + ShapeString(t.shape) + ", the network needs " + ShapeString(shape));
    }
    return t.data;
  }
  throw WeightsError(name, "missing (the network needs shape " + ShapeString(shape) + ")");
}

void RequireAllUsed(const TensorSet& set, const std::vector<std::string>& used) {
  for (const Tensor& t : set) {
    if (std::find(used.begin(), used.end(), t.name) == used.end()) {
      throw WeightsError(t.name, "is not a tensor of this network");
    }
  }
}

namespace {

/// `w` (rows × cols, row-major) transposed.
std::vector<float> Transposed(const std::vector<float>& w, int rows, int cols) {
  std::vector<float> t(w.size());
  const std::size_t r = static_cast<std::size_t>(rows), c = static_cast<std::size_t>(cols);
  for (std::size_t i = 0; i < r; ++i) {
    for (std::size_t j = 0; j < c; ++j) t[j * r + i] = w[i * c + j];
  }
  return t;
}

}  // namespace

// W is stored transposed (in × out), so Apply accumulates whole rows axpy-style: a loop the
// compiler vectorises without reordering any sum (-ffp-contract=off forbids only contraction).
Linear::Linear(const TensorSet& set, const std::string& prefix, int in, int out)
    : in_(in),
      out_(out),
      wt_(Transposed(Take(set, prefix + ".weight", {out, in}), out, in)),
      b_(Take(set, prefix + ".bias", {out})) {}

void Linear::Apply(const float* x, float* y) const {
  // y[o] = (Σ_i W[o][i] x[i], summed in order i = 0, 1, ...) + b[o], as the dot-product form.
  std::fill(y, y + out_, 0.0f);
  for (int i = 0; i < in_; ++i) {
    const float xi = x[i];
    const float* w = &wt_[static_cast<std::size_t>(i) * static_cast<std::size_t>(out_)];
    for (int o = 0; o < out_; ++o) y[o] += w[o] * xi;
  }
  for (int o = 0; o < out_; ++o) y[o] += b_[static_cast<std::size_t>(o)];
}

Conv1dCircular::Conv1dCircular(const TensorSet& set, const std::string& prefix, int cin, int cout,
                               int k, int stride, int pad, int length)
    : cin_(cin),
      cout_(cout),
      k_(k),
      stride_(stride),
      pad_(pad),
      length_(length),
      w_(Take(set, prefix + ".weight", {cout, cin, k})),
      b_(Take(set, prefix + ".bias", {cout})) {}

void Conv1dCircular::Apply(const float* x, float* y) const {
  const int n = out_length();
  for (int o = 0; o < cout_; ++o) {
    float* out = y + static_cast<std::ptrdiff_t>(o) * n;
    std::fill(out, out + n, b_[static_cast<std::size_t>(o)]);
    for (int c = 0; c < cin_; ++c) {
      const float* in = x + static_cast<std::ptrdiff_t>(c) * length_;
      const float* w = &w_[static_cast<std::size_t>((o * cin_ + c) * k_)];
      for (int j = 0; j < k_; ++j) {
        const float wj = w[j];
        // Outputs whose input sample needs no wrapping form one plain loop the compiler
        // vectorises; the few at either end wrap round. Each out[t] sums in the same order.
        const int t_lo = std::clamp((pad_ - j + stride_ - 1) / stride_, 0, n);
        const int t_hi = std::max(t_lo, std::min(n, (length_ - 1 + pad_ - j) / stride_ + 1));
        const float* base = in + j - pad_;
        for (int t = 0; t < t_lo; ++t) out[t] += wj * in[Wrap(t * stride_ + j - pad_)];
        if (stride_ == 1) {
          for (int t = t_lo; t < t_hi; ++t) out[t] += wj * base[t];
        } else {
          for (int t = t_lo; t < t_hi; ++t) out[t] += wj * base[t * stride_];
        }
        for (int t = t_hi; t < n; ++t) out[t] += wj * in[Wrap(t * stride_ + j - pad_)];
      }
    }
  }
}

Conv2d::Conv2d(const TensorSet& set, const std::string& prefix, int cin, int cout, int k,
               int stride, int pad, int size)
    : cin_(cin),
      cout_(cout),
      k_(k),
      stride_(stride),
      pad_(pad),
      size_(size),
      w_(Take(set, prefix + ".weight", {cout, cin, k, k})),
      b_(Take(set, prefix + ".bias", {cout})),
      wt_(Transposed(w_, cout, cin * k * k)),
      acc_(static_cast<std::size_t>(cout)) {}

void Conv2d::Apply(const float* x, float* y) const {
  const int m = out_side();
  const std::ptrdiff_t plane_in = static_cast<std::ptrdiff_t>(size_) * size_;
  const std::ptrdiff_t plane_out = static_cast<std::ptrdiff_t>(m) * m;
  if (k_ == 1 && stride_ == 1 && pad_ == 0) {
    // A pointwise convolution: one axpy over the whole plane per input channel.
    for (int o = 0; o < cout_; ++o) {
      float* out = y + o * plane_out;
      std::fill(out, out + plane_out, b_[static_cast<std::size_t>(o)]);
      for (int c = 0; c < cin_; ++c) {
        const float w = w_[static_cast<std::size_t>(o * cin_ + c)];
        const float* in = x + c * plane_in;
        for (std::ptrdiff_t q = 0; q < plane_out; ++q) out[q] += w * in[q];
      }
    }
    return;
  }
  // Pixel by pixel, every output channel at once (an axpy over the transposed weights per
  // tap); each output sums bias, then the taps inside the map in (c, ky, kx) order.
  float* acc = acc_.data();
  const std::size_t cout = static_cast<std::size_t>(cout_);
  for (int r = 0; r < m; ++r) {
    for (int q = 0; q < m; ++q) {
      std::copy(b_.begin(), b_.end(), acc);
      for (int c = 0; c < cin_; ++c) {
        const float* in = x + c * plane_in;
        for (int ky = 0; ky < k_; ++ky) {
          const int row = r * stride_ + ky - pad_;
          if (row < 0 || row >= size_) continue;
          for (int kx = 0; kx < k_; ++kx) {
            const int col = q * stride_ + kx - pad_;
            if (col < 0 || col >= size_) continue;
            const float v = in[static_cast<std::ptrdiff_t>(row) * size_ + col];
            const float* w = &wt_[static_cast<std::size_t>((c * k_ + ky) * k_ + kx) * cout];
            for (std::size_t o = 0; o < cout; ++o) acc[o] += w[o] * v;
          }
        }
      }
      float* out = y + static_cast<std::ptrdiff_t>(r) * m + q;
      for (std::size_t o = 0; o < cout; ++o)
        out[static_cast<std::ptrdiff_t>(o) * plane_out] = acc[o];
    }
  }
}

void Relu(std::span<float> x) {
  for (float& v : x) v = v > 0.0f ? v : 0.0f;
}

void Tanh(std::span<float> x) {
  for (float& v : x) v = std::tanh(v);
}

void Add(std::span<float> x, std::span<const float> y) {
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += y[i];
}

}  // namespace dgap::baselines::nn
