// SPDX-License-Identifier: MIT
#pragma once

// The few float32 layers the learned baselines need (conv1d with circular padding, conv2d with
// zero padding, linear), in PyTorch's weight layouts, for a forward pass without libtorch.
// Layers own their weights; Apply writes into caller-provided buffers and never allocates.

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace dgap::baselines::nn {

/// A named float32 tensor (row-major, PyTorch's layout) as read from a weights file.
struct Tensor {
  std::string name;
  std::vector<int> shape;
  std::vector<float> data;
};

/// A weights file's tensors, in file order.
using TensorSet = std::vector<Tensor>;

/// A tensor missing from a TensorSet or with the wrong shape; what() names the tensor.
class WeightsError : public std::invalid_argument {
 public:
  WeightsError(const std::string& tensor, const std::string& message)
      : std::invalid_argument(tensor + ": " + message), tensor_(tensor) {}
  const std::string& tensor() const { return tensor_; }

 private:
  std::string tensor_;
};

/// The data of the tensor `name`, which must have exactly `shape`. @throws WeightsError.
std::vector<float> Take(const TensorSet& set, const std::string& name,
                        const std::vector<int>& shape);

/// Every tensor of `set` was taken by a layer (a file with extra tensors belongs to another
/// network). @throws WeightsError naming the first unused one.
void RequireAllUsed(const TensorSet& set, const std::vector<std::string>& used);

/// y = W x + b, W out × in.
class Linear {
 public:
  Linear() = default;
  /// Takes `<prefix>.weight` (out × in) and `<prefix>.bias` (out). @throws WeightsError.
  Linear(const TensorSet& set, const std::string& prefix, int in, int out);
  void Apply(const float* x, float* y) const;
  int in() const { return in_; }
  int out() const { return out_; }

 private:
  int in_{0}, out_{0};
  std::vector<float> wt_, b_;  ///< W transposed (in × out), b
};

/// 1-D convolution over `length` samples with circular padding `pad` (a 360° scan has no ends).
class Conv1dCircular {
 public:
  Conv1dCircular() = default;
  /// Takes `<prefix>.weight` (cout × cin × k) and `<prefix>.bias`. @throws WeightsError.
  Conv1dCircular(const TensorSet& set, const std::string& prefix, int cin, int cout, int k,
                 int stride, int pad, int length);
  /// x is cin × length, y is cout × out_length().
  void Apply(const float* x, float* y) const;
  int out_length() const { return (length_ + 2 * pad_ - k_) / stride_ + 1; }
  int out_size() const { return cout_ * out_length(); }

 private:
  /// The sample index s of a circularly padded input, for s ∈ [−length, 2 length).
  int Wrap(int s) const { return s < 0 ? s + length_ : (s >= length_ ? s - length_ : s); }

  int cin_{0}, cout_{0}, k_{0}, stride_{1}, pad_{0}, length_{0};
  std::vector<float> w_, b_;
};

/// 2-D convolution over a size × size map with zero padding. Apply uses a scratch buffer of the
/// layer's own, so one layer must not be applied from two threads at once.
class Conv2d {
 public:
  Conv2d() = default;
  /// Takes `<prefix>.weight` (cout × cin × k × k) and `<prefix>.bias`. @throws WeightsError.
  Conv2d(const TensorSet& set, const std::string& prefix, int cin, int cout, int k, int stride,
         int pad, int size);
  /// x is cin × size × size, y is cout × out_side() × out_side().
  void Apply(const float* x, float* y) const;
  int out_side() const { return (size_ + 2 * pad_ - k_) / stride_ + 1; }
  int out_size() const { return cout_ * out_side() * out_side(); }

 private:
  int cin_{0}, cout_{0}, k_{0}, stride_{1}, pad_{0}, size_{0};
  std::vector<float> w_, b_;
  std::vector<float> wt_;           ///< weights as [cin][k][k][cout], for the pixel-major loop
  mutable std::vector<float> acc_;  ///< one pixel's cout sums (scratch, sized at construction)
};

void Relu(std::span<float> x);
void Tanh(std::span<float> x);
/// x += y, elementwise.
void Add(std::span<float> x, std::span<const float> y);

}  // namespace dgap::baselines::nn
