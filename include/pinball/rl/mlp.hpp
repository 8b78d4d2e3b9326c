// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// A small multilayer perceptron for value-based deep RL (DQN): float32, Eigen storage, one
// column per sample. sizes = {in, h1, ..., out}; layer l maps sizes[l] to sizes[l+1] as
//   z = W_l a + b_l,   a' = relu(z) for the hidden layers, a' = z for the output layer.
// Trained by backpropagation (Rumelhart, Hinton & Williams 1986) and Adam (Kingma & Ba 2015).
//
// Determinism: every result element is computed in one fixed order, whatever the batch size,
// the sample's column in the batch or the CPU. A forward pass sums W(i,0) x(0), W(i,1) x(1),
// ... one after the other from 0, then adds the bias. The products are src/rl/mlp.cpp's own
// kernels (four-float vectors, no fused multiply-add: the build's -ffp-contract=off) and
// Adam's square root is the exact one: not Eigen's GEMM (its blocking follows the cache sizes
// it reads from the CPU, and its matrix-vector product sums in another order than its
// matrix-matrix product) nor Eigen's float sqrt (a hardware reciprocal-root estimate refined
// by Newton, whose bits differ between CPU vendors). So a batch's column j is bit-identical to
// sample j alone, and a seed with its inputs gives the same bits on every machine and build
// (mlp_test pins hashes: the same at -O0, -O3, and -O3 -mavx2 -mfma). Nothing starts a thread.
//
// Thread safety: an Mlp is a plain value (copy or assign it to make a target network). Its
// const members touch only the Workspace they are given: any number of threads may run
// forward() or forward_train() / backward() on one shared const Mlp at once, each with its own
// Workspace and Gradients. Adam::step() writes the network and must not overlap them.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pinball/core/rng.hpp"
#include "pinball/rl/binary_io.hpp"

namespace pinball {

using MatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;  // column-major
using VectorF = Eigen::Matrix<float, Eigen::Dynamic, 1>;

class Mlp {
 public:
  // Limits for the constructor and load(): 2 to 8 sizes (1 to 7 layers), each 1 to 4096.
  static constexpr int kMinSizes = 2, kMaxSizes = 8, kMaxWidth = 4096;

  // Scratch memory for the passes. Its buffers only grow: after the first call at the largest
  // batch size, forward, forward_train and backward allocate nothing, whatever batch sizes
  // follow (acting with batch 1 and learning with batch 64 can share one Workspace). One
  // Workspace per thread. forward() may run between forward_train() and backward() on the
  // same Workspace without disturbing the activations backward() needs.
  class Workspace {
   public:
    // The output of the last forward_train(): outputs() x batch().
    Eigen::Map<const MatrixF> output() const;
    // The batch size of the last forward_train() (0 before the first).
    int batch() const { return batch_; }

   private:
    friend class Mlp;
    std::vector<std::vector<float>> act_;  // [0]: the input; [l + 1]: layer l's output
    std::vector<float> ping_, pong_;       // forward's hidden layers, backward's deltas
    int outputs_ = 0, batch_ = 0;
  };

  // dLoss/dParameter, the parameters' shapes: w[l] is sizes[l+1] x sizes[l], b[l] sizes[l+1].
  // backward() adds to it; set_zero() before a new sum.
  struct Gradients {
    Gradients() = default;
    explicit Gradients(const Mlp& net);  // zero
    void set_zero();
    // The global L2 norm over every weight and bias (summed in double, in a fixed order).
    double norm() const;
    std::vector<MatrixF> w;
    std::vector<VectorF> b;
  };

  Mlp() = default;
  // He-uniform weights (He et al. 2015): layer l's are drawn in storage (column-major) order,
  // layer after layer, each float(rng.uniform(-r, r)) with r = sqrt(6 / sizes[l]); biases 0.
  // The same seed gives the same bits. Throws UserError for sizes outside the limits.
  Mlp(const std::vector<int>& sizes, Rng& rng);

  const std::vector<int>& sizes() const { return sizes_; }
  int inputs() const { return sizes_.empty() ? 0 : sizes_.front(); }
  int outputs() const { return sizes_.empty() ? 0 : sizes_.back(); }
  int layers() const { return static_cast<int>(w_.size()); }
  // Weights and biases of every layer.
  std::size_t parameter_count() const;

  // Layer l's weights (sizes[l+1] x sizes[l]) and biases, for export, tests, initialisation.
  const MatrixF& weight(int l) const { return w_[static_cast<std::size_t>(l)]; }
  MatrixF& weight(int l) { return w_[static_cast<std::size_t>(l)]; }
  const VectorF& bias(int l) const { return b_[static_cast<std::size_t>(l)]; }
  VectorF& bias(int l) { return b_[static_cast<std::size_t>(l)]; }

  // Inference. x: inputs() x batch, column-major, one column per sample; y: outputs() x batch.
  void forward(const float* x, int batch, float* y, Workspace& ws) const;
  // One sample: inputs() floats in, outputs() floats out.
  void forward(const float* x, float* y, Workspace& ws) const { forward(x, 1, y, ws); }
  // y is resized to outputs() x x.cols() (no allocation when it already has that shape); y
  // must not be x.
  void forward(const MatrixF& x, MatrixF& y, Workspace& ws) const;

  // Training: forward_train() runs forward keeping every layer's activations (and a copy of x)
  // in ws; ws.output() is its result, bit-identical to forward()'s. backward() then takes
  // dout = dLoss/dOutput (outputs() x ws.batch()) and adds dLoss/dParameter to g (it may be
  // called more than once for one forward_train, with the same or other dout).
  void forward_train(const float* x, int batch, Workspace& ws) const;
  void forward_train(const MatrixF& x, Workspace& ws) const {
    forward_train(x.data(), static_cast<int>(x.cols()), ws);
  }
  void backward(const float* dout, Workspace& ws, Gradients& g) const;
  void backward(const MatrixF& dout, Workspace& ws, Gradients& g) const;

  // Binary form: u32 count of sizes, u32 each, then per layer the raw floats of W (column-major)
  // and b. load() checks the sizes against the limits and the length before allocating, and
  // throws UserError (BinaryReader::fail) for anything else.
  void save(BinaryWriter& w) const;
  static Mlp load(BinaryReader& r);

 private:
  std::vector<int> sizes_;
  std::vector<MatrixF> w_;
  std::vector<VectorF> b_;
};

struct AdamConfig {
  double lr = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;
  // Global gradient-norm clipping: when norm(g) > max_grad_norm, the step uses
  // g * max_grad_norm / norm(g) (Pascanu et al. 2013). <= 0: off.
  double max_grad_norm = 0;
};

// Adam (Kingma & Ba 2015, Algorithm 1), one moment pair per parameter (float). Step t:
//   m <- beta1 m + (1 - beta1) g,   v <- beta2 v + (1 - beta2) g^2
//   theta <- theta - lr_t m / (sqrt(v) + eps_t),
//   lr_t = lr sqrt(1 - beta2^t) / (1 - beta1^t),   eps_t = eps sqrt(1 - beta2^t)
// which is the paper's lr m^ / (sqrt(v^) + eps) with m^ = m / (1 - beta1^t), v^ = v / (1 -
// beta2^t), rearranged as in its section 2. beta^t are running products in double, saved with
// the moments, so a reloaded optimiser continues bit-identically.
class Adam {
 public:
  Adam() = default;
  // Zero moments shaped like net's parameters, step 0.
  Adam(const Mlp& net, const AdamConfig& config);

  // One update of net (the network the optimiser was made for) with gradients g.
  void step(Mlp& net, const Mlp::Gradients& g);

  const AdamConfig& config() const { return config_; }
  // For schedules: takes effect at the next step (the moments are kept).
  void set_lr(double lr) { config_.lr = lr; }
  std::uint64_t steps() const { return t_; }
  // With clipping on, the gradient norm of the last step before clipping; otherwise 0.
  double last_grad_norm() const { return last_norm_; }

  // State: step count, beta1^t and beta2^t, the layer sizes, then m and v per layer (raw
  // floats). The configuration is not saved: it belongs to the agent's parameters. load()
  // throws UserError if the sizes are not net's or the bytes end early.
  void save(BinaryWriter& w) const;
  void load(BinaryReader& r, const Mlp& net);

 private:
  AdamConfig config_;
  std::uint64_t t_ = 0;
  double beta1_pow_ = 1, beta2_pow_ = 1;
  double last_norm_ = 0;
  std::vector<int> sizes_;
  Mlp::Gradients m_, v_;
};

}  // namespace pinball
