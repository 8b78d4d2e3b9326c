// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/rl/mlp.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "pinball/core/check.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#elif defined(__aarch64__)
#include <arm_neon.h>
#endif

namespace pinball {

namespace {

// The kernels. Four floats a vector (GCC/clang vector extensions: SSE on x86-64, NEON on
// arm64, scalar code elsewhere), lane by lane the same IEEE operations as the scalar tails, so
// how a product is cut into blocks never changes a bit of its result.
typedef float V4 __attribute__((vector_size(16)));

inline V4 load4(const float* p) {
  V4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store4(float* p, V4 v) {
  std::memcpy(p, &v, sizeof v);
}
inline V4 splat(float x) {
  return V4{x, x, x, x};
}
inline V4 relu4(V4 v) {
  return v > V4{} ? v : V4{};
}
inline float relu(float v) {
  return v > 0 ? v : 0.0f;
}

// What a product's kernel does with each sum s(i, c) it finishes.
enum class Out {
  kBiasRelu,  // C = relu(s + bias[i])
  kBias,      // C = s + bias[i]
  kAdd,       // C += s
};

template <Out kMode>
inline float finish(float s, float c_old, const float* bias, int i) {
  if constexpr (kMode == Out::kBiasRelu) return relu(s + bias[i]);
  if constexpr (kMode == Out::kBias) return s + bias[i];
  return c_old + s;
}

// "NN" products: C(i, c) <op> sum over s = 0 .. K-1, in that order from 0, of
//   A[i + s lda] * B[s bs + c bc]
// for i < m, c < n, C(i, c) at C[i + c ldc]. With A = W, B = x (bs 1, bc rows of x) it is the
// forward pass; with A = delta, B = the layer's input (bs its rows, bc 1) the weight gradient.
struct NN {
  int K;
  const float* A;
  int lda;
  const float* B;
  int bs, bc;
  float* C;
  int ldc;
  const float* bias;
};

// Rows i0 .. i0 + 4P - 1, columns c0 .. c0 + NB - 1: NB x P vector accumulators.
template <int P, int NB, Out kMode>
inline void nn_block(const NN& q, int i0, int c0) {
  V4 acc[NB][P];
  for (int c = 0; c < NB; ++c)
    for (int p = 0; p < P; ++p) acc[c][p] = V4{};
  const float* a = q.A + i0;
  const float* b = q.B + static_cast<std::ptrdiff_t>(c0) * q.bc;
  for (int s = 0; s < q.K; ++s) {
    V4 av[P];
    for (int p = 0; p < P; ++p) av[p] = load4(a + 4 * p);
    for (int c = 0; c < NB; ++c) {
      const V4 x = splat(b[static_cast<std::ptrdiff_t>(c) * q.bc]);
      for (int p = 0; p < P; ++p) acc[c][p] += av[p] * x;
    }
    a += q.lda;
    b += q.bs;
  }
  for (int c = 0; c < NB; ++c) {
    float* out = q.C + static_cast<std::ptrdiff_t>(c0 + c) * q.ldc + i0;
    for (int p = 0; p < P; ++p) {
      V4 v = acc[c][p];
      if constexpr (kMode == Out::kAdd) {
        store4(out + 4 * p, load4(out + 4 * p) + v);
      } else {
        v += load4(q.bias + i0 + 4 * p);
        if constexpr (kMode == Out::kBiasRelu) v = relu4(v);
        store4(out + 4 * p, v);
      }
    }
  }
}

// One row i (the rows past the last multiple of four), columns c0 .. c0 + n - 1.
template <Out kMode>
void nn_row(const NN& q, int i, int c0, int n) {
  for (int c = c0; c < c0 + n; ++c) {
    float s = 0;
    const float* a = q.A + i;
    const float* b = q.B + static_cast<std::ptrdiff_t>(c) * q.bc;
    for (int k = 0; k < q.K; ++k) {
      s += *a * *b;
      a += q.lda;
      b += q.bs;
    }
    float& out = q.C[static_cast<std::ptrdiff_t>(c) * q.ldc + i];
    out = finish<kMode>(s, out, q.bias, i);
  }
}

// Row blocks of 4P (P as large as kMaxP allows) over the columns c0 .. c0 + n - 1, NB at a
// time (n a multiple of NB). Rows outside, columns inside: A's block stays in L1 while B
// streams past it.
template <int P, int NB, Out kMode>
inline void nn_rows_of(const NN& q, int i0, int c0, int n) {
  for (int c = c0; c < c0 + n; c += NB) nn_block<P, NB, kMode>(q, i0, c);
}

template <int P, int NB, Out kMode>
inline void nn_tail(const NN& q, int quads, int i0, int c0, int n) {
  if constexpr (P >= 1) {
    if (quads == P) {
      nn_rows_of<P, NB, kMode>(q, i0, c0, n);
    } else {
      nn_tail<P - 1, NB, kMode>(q, quads, i0, c0, n);
    }
  }
}

template <int NB, int kMaxP, Out kMode>
void nn_columns(const NN& q, int m, int c0, int n) {
  const int m4 = m & ~3;
  int i = 0;
  for (; i + 4 * kMaxP <= m4; i += 4 * kMaxP) nn_rows_of<kMaxP, NB, kMode>(q, i, c0, n);
  if (i < m4) nn_tail<kMaxP - 1, NB, kMode>(q, (m4 - i) / 4, i, c0, n);
}

// kP4: row blocks of 4 kP4 for four columns at a time (measured on 256 x 256, batch 64, SSE2:
// 2 for the forward pass, 3 for the weight gradient). Fewer columns, taller blocks: eight or
// nine accumulators of the sixteen vector registers.
template <Out kMode, int kP4>
void nn_product(const NN& q, int m, int n) {
  const int n4 = n & ~3;
  if (n4 > 0) nn_columns<4, kP4, kMode>(q, m, 0, n4);
  switch (n - n4) {
    case 1:
      nn_columns<1, 8, kMode>(q, m, n4, 1);
      break;
    case 2:
      nn_columns<2, 4, kMode>(q, m, n4, 2);
      break;
    case 3:
      nn_columns<3, 3, kMode>(q, m, n4, 3);
      break;
    default:
      break;
  }
  for (int i = m & ~3; i < m; ++i) nn_row<kMode>(q, i, 0, n);
}

// "TN" product for the backward pass: C(k, j) = mask(k, j) > 0 ? d(k, j) : 0 with
//   d(k, j) = sum over i < K of A[i + k lda] * B[i + j ldb]
// (A = W, B = delta: W^T delta through the ReLU of the layer's input, mask = that input).
// Each sum: four lanes, lane r over i = r, r + 4, ... up to the last multiple of four, then
// (l0 + l1) + (l2 + l3), then the remaining i one by one.
struct TN {
  int K;
  const float* A;
  int lda;
  const float* B;
  int ldb;
  float* C;
  int ldc;
  const float* mask;
};

inline float reduce4(V4 v) {
  return (v[0] + v[1]) + (v[2] + v[3]);
}

// reduce4 of four vectors at once: {reduce4(a), reduce4(b), reduce4(c), reduce4(d)}, the same
// additions in the same order (a 4 x 4 transpose, then lane sums).
inline V4 reduce4x4(V4 a, V4 b, V4 c, V4 d) {
  const V4 ab0 = __builtin_shufflevector(a, b, 0, 4, 1, 5);
  const V4 ab1 = __builtin_shufflevector(a, b, 2, 6, 3, 7);
  const V4 cd0 = __builtin_shufflevector(c, d, 0, 4, 1, 5);
  const V4 cd1 = __builtin_shufflevector(c, d, 2, 6, 3, 7);
  const V4 l0 = __builtin_shufflevector(ab0, cd0, 0, 1, 4, 5);
  const V4 l1 = __builtin_shufflevector(ab0, cd0, 2, 3, 6, 7);
  const V4 l2 = __builtin_shufflevector(ab1, cd1, 0, 1, 4, 5);
  const V4 l3 = __builtin_shufflevector(ab1, cd1, 2, 3, 6, 7);
  return (l0 + l1) + (l2 + l3);
}

// Columns k0 .. k0 + KB - 1 of A (rows k of C), columns j0 .. j0 + JB - 1 of B.
template <int KB, int JB>
inline void tn_block(const TN& q, int k0, int j0) {
  V4 acc[JB][KB];
  for (int j = 0; j < JB; ++j)
    for (int k = 0; k < KB; ++k) acc[j][k] = V4{};
  const int K4 = q.K & ~3;
  const float* a = q.A + static_cast<std::ptrdiff_t>(k0) * q.lda;
  const float* b = q.B + static_cast<std::ptrdiff_t>(j0) * q.ldb;
  for (int i = 0; i < K4; i += 4) {
    V4 av[KB], bv[JB];
    for (int k = 0; k < KB; ++k) av[k] = load4(a + static_cast<std::ptrdiff_t>(k) * q.lda + i);
    for (int j = 0; j < JB; ++j) bv[j] = load4(b + static_cast<std::ptrdiff_t>(j) * q.ldb + i);
    for (int j = 0; j < JB; ++j)
      for (int k = 0; k < KB; ++k) acc[j][k] += av[k] * bv[j];
  }
  for (int j = 0; j < JB; ++j) {
    const float* bj = b + static_cast<std::ptrdiff_t>(j) * q.ldb;
    const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(j0 + j) * q.ldc + k0;
    if constexpr (KB == 4) {
      // C's rows k0 .. k0 + 3 are adjacent: one vector for them.
      V4 s = reduce4x4(acc[j][0], acc[j][1], acc[j][2], acc[j][3]);
      for (int i = K4; i < q.K; ++i) {
        const V4 ai{a[i], a[q.lda + i], a[2 * static_cast<std::ptrdiff_t>(q.lda) + i],
                    a[3 * static_cast<std::ptrdiff_t>(q.lda) + i]};
        s += ai * splat(bj[i]);
      }
      store4(q.C + at, load4(q.mask + at) > V4{} ? s : V4{});
    } else {
      for (int k = 0; k < KB; ++k) {
        const float* ak = a + static_cast<std::ptrdiff_t>(k) * q.lda;
        float s = reduce4(acc[j][k]);
        for (int i = K4; i < q.K; ++i) s += ak[i] * bj[i];
        q.C[at + k] = q.mask[at + k] > 0 ? s : 0.0f;
      }
    }
  }
}

// Rows k0 .. k0 + KB - 1 of C over all n columns, two at a time.
template <int KB>
inline void tn_rows(const TN& q, int k0, int n) {
  int j = 0;
  for (; j + 2 <= n; j += 2) tn_block<KB, 2>(q, k0, j);
  if (j < n) tn_block<KB, 1>(q, k0, j);
}

void tn_product(const TN& q, int m, int n) {
  int k = 0;
  for (; k + 4 <= m; k += 4) tn_rows<4>(q, k, n);
  switch (m - k) {
    case 1:
      tn_rows<1>(q, k, n);
      break;
    case 2:
      tn_rows<2>(q, k, n);
      break;
    case 3:
      tn_rows<3>(q, k, n);
      break;
    default:
      break;
  }
}

// Grows v to at least n floats (never shrinks: no allocation once it has been large enough).
float* room(std::vector<float>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
  return v.data();
}

// Sum of squares in double: eight lanes (lane r over i = r, r + 8, ...), added pairwise,
// then the tail one by one.
double sum_squares(const float* p, std::size_t n) {
  double l[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  const std::size_t n8 = n & ~std::size_t{7};
  for (std::size_t i = 0; i < n8; i += 8) {
    for (std::size_t r = 0; r < 8; ++r) {
      const double x = p[i + r];
      l[r] += x * x;
    }
  }
  double s = ((l[0] + l[1]) + (l[2] + l[3])) + ((l[4] + l[5]) + (l[6] + l[7]));
  for (std::size_t i = n8; i < n; ++i) s += static_cast<double>(p[i]) * p[i];
  return s;
}

void check_sizes(const std::vector<int>& sizes) {
  const int n = static_cast<int>(sizes.size());
  if (n < Mlp::kMinSizes || n > Mlp::kMaxSizes)
    throw UserError("network: " + std::to_string(n) + " layer sizes (need " +
                    std::to_string(Mlp::kMinSizes) + " to " + std::to_string(Mlp::kMaxSizes) + ")");
  for (int s : sizes)
    if (s < 1 || s > Mlp::kMaxWidth)
      throw UserError("network: layer size " + std::to_string(s) + " (need 1 to " +
                      std::to_string(Mlp::kMaxWidth) + ")");
}

template <class M>
void write_floats(BinaryWriter& w, const M& m) {
  if (m.size() > 0) w.raw(m.data(), static_cast<std::size_t>(m.size()) * sizeof(float));
}
template <class M>
void read_floats(BinaryReader& r, M& m) {
  if (m.size() > 0) r.raw(m.data(), static_cast<std::size_t>(m.size()) * sizeof(float));
}

// Reads the u32 count and the sizes, within the limits, and checks that `copies` sets of such
// parameters (floats) can still follow; fails through r otherwise.
std::vector<int> read_sizes(BinaryReader& r, std::size_t copies) {
  const std::uint32_t n = r.u32();
  if (n < static_cast<std::uint32_t>(Mlp::kMinSizes) ||
      n > static_cast<std::uint32_t>(Mlp::kMaxSizes))
    r.fail("network with " + std::to_string(n) + " layer sizes");
  std::vector<int> sizes(n);
  for (int& s : sizes) {
    const std::uint32_t v = r.u32();
    if (v < 1 || v > static_cast<std::uint32_t>(Mlp::kMaxWidth))
      r.fail("network layer size " + std::to_string(v));
    s = static_cast<int>(v);
  }
  std::size_t floats = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l)
    floats += static_cast<std::size_t>(sizes[l + 1]) * (static_cast<std::size_t>(sizes[l]) + 1);
  if (floats * copies * sizeof(float) > r.remaining()) r.fail("truncated network");
  return sizes;
}

}  // namespace

// --- Workspace, Gradients ---------------------------------------------------------------------

Eigen::Map<const MatrixF> Mlp::Workspace::output() const {
  if (batch_ == 0) return Eigen::Map<const MatrixF>(nullptr, outputs_, 0);
  return Eigen::Map<const MatrixF>(act_.back().data(), outputs_, batch_);
}

Mlp::Gradients::Gradients(const Mlp& net) {
  for (int l = 0; l < net.layers(); ++l) {
    w.push_back(MatrixF::Zero(net.weight(l).rows(), net.weight(l).cols()));
    b.push_back(VectorF::Zero(net.bias(l).size()));
  }
}

void Mlp::Gradients::set_zero() {
  for (MatrixF& m : w) m.setZero();
  for (VectorF& v : b) v.setZero();
}

double Mlp::Gradients::norm() const {
  double s = 0;
  for (std::size_t l = 0; l < w.size(); ++l) {
    s += sum_squares(w[l].data(), static_cast<std::size_t>(w[l].size()));
    s += sum_squares(b[l].data(), static_cast<std::size_t>(b[l].size()));
  }
  return std::sqrt(s);
}

// --- Mlp ---------------------------------------------------------------------------------------

Mlp::Mlp(const std::vector<int>& sizes, Rng& rng) : sizes_(sizes) {
  check_sizes(sizes);
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    MatrixF w(sizes[l + 1], sizes[l]);
    const double r = std::sqrt(6.0 / sizes[l]);
    float* p = w.data();
    for (Eigen::Index i = 0; i < w.size(); ++i) p[i] = static_cast<float>(rng.uniform(-r, r));
    w_.push_back(std::move(w));
    b_.push_back(VectorF::Zero(sizes[l + 1]));
  }
}

std::size_t Mlp::parameter_count() const {
  std::size_t n = 0;
  for (std::size_t l = 0; l < w_.size(); ++l)
    n += static_cast<std::size_t>(w_[l].size() + b_[l].size());
  return n;
}

namespace {

// Layer l of `net`: y = W x + b (relu unless last), x and y with `batch` columns.
void layer_forward(const MatrixF& w, const VectorF& b, bool last, const float* x, int batch,
                   float* y) {
  const int out = static_cast<int>(w.rows()), in = static_cast<int>(w.cols());
  const NN q{in, w.data(), out, x, 1, in, y, out, b.data()};
  if (last) {
    nn_product<Out::kBias, 2>(q, out, batch);
  } else {
    nn_product<Out::kBiasRelu, 2>(q, out, batch);
  }
}

}  // namespace

void Mlp::forward(const float* x, int batch, float* y, Workspace& ws) const {
  PINBALL_DCHECK(!w_.empty());
  PINBALL_DCHECK_GE(batch, 0);
  if (batch == 0) return;
  int widest = 0;
  for (std::size_t l = 1; l + 1 < sizes_.size(); ++l) widest = std::max(widest, sizes_[l]);
  const std::size_t n = static_cast<std::size_t>(widest) * static_cast<std::size_t>(batch);
  float* bufs[2] = {room(ws.ping_, n), room(ws.pong_, n)};
  const float* in = x;
  const std::size_t last = w_.size() - 1;
  for (std::size_t l = 0; l < w_.size(); ++l) {
    float* out = l == last ? y : bufs[l & 1];
    layer_forward(w_[l], b_[l], l == last, in, batch, out);
    in = out;
  }
}

void Mlp::forward(const MatrixF& x, MatrixF& y, Workspace& ws) const {
  PINBALL_DCHECK_EQ(x.rows(), inputs());
  y.resize(outputs(), x.cols());
  forward(x.data(), static_cast<int>(x.cols()), y.data(), ws);
}

void Mlp::forward_train(const float* x, int batch, Workspace& ws) const {
  PINBALL_DCHECK(!w_.empty());
  PINBALL_DCHECK_GE(batch, 0);
  const std::size_t bn = static_cast<std::size_t>(batch);
  if (ws.act_.size() < sizes_.size()) ws.act_.resize(sizes_.size());
  ws.outputs_ = outputs();
  ws.batch_ = batch;
  if (batch == 0) return;
  const std::size_t n_in = static_cast<std::size_t>(sizes_[0]) * bn;
  std::memcpy(room(ws.act_[0], n_in), x, n_in * sizeof(float));
  for (std::size_t l = 0; l < w_.size(); ++l) {
    float* out = room(ws.act_[l + 1], static_cast<std::size_t>(sizes_[l + 1]) * bn);
    layer_forward(w_[l], b_[l], l + 1 == w_.size(), ws.act_[l].data(), batch, out);
  }
}

void Mlp::backward(const float* dout, Workspace& ws, Gradients& g) const {
  PINBALL_DCHECK_EQ(g.w.size(), w_.size());
  PINBALL_DCHECK_EQ(ws.outputs_, outputs());
  const int batch = ws.batch_;
  if (batch == 0) return;
  int widest = 0;
  for (std::size_t l = 1; l < sizes_.size(); ++l) widest = std::max(widest, sizes_[l]);
  const std::size_t n = static_cast<std::size_t>(widest) * static_cast<std::size_t>(batch);
  float* bufs[2] = {room(ws.ping_, n), room(ws.pong_, n)};
  const float* delta = dout;  // dLoss/dz of layer l (the output layer is linear)
  for (std::size_t l = w_.size(); l-- > 0;) {
    const int out = sizes_[l + 1], in = sizes_[l];
    const float* a = ws.act_[l].data();  // layer l's input
    MatrixF& gw = g.w[l];
    PINBALL_DCHECK_EQ(gw.rows(), out);
    PINBALL_DCHECK_EQ(gw.cols(), in);
    // dW += delta a^T, summed over the batch in order.
    nn_product<Out::kAdd, 3>(NN{batch, delta, out, a, in, 1, gw.data(), out, nullptr}, out, in);
    // db += delta's rows, summed over the batch in order.
    float* gb = g.b[l].data();
    for (int j = 0; j < batch; ++j) {
      const float* dj = delta + static_cast<std::ptrdiff_t>(j) * out;
      for (int i = 0; i < out; ++i) gb[i] += dj[i];
    }
    if (l == 0) break;  // no gradient for the input
    // The previous layer's delta: (W^T delta) through its ReLU (its output a > 0).
    float* prev = bufs[l & 1];
    tn_product(TN{out, w_[l].data(), out, delta, out, prev, in, a}, in, batch);
    delta = prev;
  }
}

void Mlp::backward(const MatrixF& dout, Workspace& ws, Gradients& g) const {
  PINBALL_DCHECK_EQ(dout.rows(), outputs());
  PINBALL_DCHECK_EQ(dout.cols(), ws.batch());
  backward(dout.data(), ws, g);
}

void Mlp::save(BinaryWriter& w) const {
  w.u32(static_cast<std::uint32_t>(sizes_.size()));
  for (int s : sizes_) w.u32(static_cast<std::uint32_t>(s));
  for (std::size_t l = 0; l < w_.size(); ++l) {
    write_floats(w, w_[l]);
    write_floats(w, b_[l]);
  }
}

Mlp Mlp::load(BinaryReader& r) {
  Mlp net;
  net.sizes_ = read_sizes(r, 1);
  for (std::size_t l = 0; l + 1 < net.sizes_.size(); ++l) {
    MatrixF w(net.sizes_[l + 1], net.sizes_[l]);
    VectorF b(net.sizes_[l + 1]);
    read_floats(r, w);
    read_floats(r, b);
    net.w_.push_back(std::move(w));
    net.b_.push_back(std::move(b));
  }
  return net;
}

// --- Adam --------------------------------------------------------------------------------------

Adam::Adam(const Mlp& net, const AdamConfig& config)
    : config_(config), sizes_(net.sizes()), m_(net), v_(net) {}

namespace {

struct AdamScalars {
  float b1, c1, b2, c2, lr, eps, scale;
  bool scaled;
};

// Four at a time with the kernels' vectors and an exact square root, then one by one (the same
// IEEE operations lane by lane). Not Eigen's .sqrt(): for float packets it is _mm_rsqrt_ps and a
// Newton step (EIGEN_FAST_MATH, on by default), whose bits differ between CPU vendors.
inline V4 sqrt4(V4 v) {
#if defined(__SSE2__)
  return _mm_sqrt_ps(v);
#elif defined(__aarch64__)
  return vsqrtq_f32(v);
#else
  return V4{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])};
#endif
}

template <bool kScaled>
void adam_update(float* theta, const float* g, float* m, float* v, std::size_t n,
                 const AdamScalars& k) {
  const std::size_t n4 = n & ~std::size_t{3};
  const V4 b1 = splat(k.b1), c1 = splat(k.c1), b2 = splat(k.b2), c2 = splat(k.c2);
  const V4 lr = splat(k.lr), eps = splat(k.eps), scale = splat(k.scale);
  for (std::size_t i = 0; i < n4; i += 4) {
    V4 gi = load4(g + i);
    if constexpr (kScaled) gi = gi * scale;
    const V4 mi = b1 * load4(m + i) + c1 * gi;
    const V4 vi = b2 * load4(v + i) + c2 * (gi * gi);
    store4(m + i, mi);
    store4(v + i, vi);
    store4(theta + i, load4(theta + i) - lr * mi / (sqrt4(vi) + eps));
  }
  for (std::size_t i = n4; i < n; ++i) {
    float gi = g[i];
    if constexpr (kScaled) gi = gi * k.scale;
    const float mi = k.b1 * m[i] + k.c1 * gi;
    const float vi = k.b2 * v[i] + k.c2 * (gi * gi);
    m[i] = mi;
    v[i] = vi;
    theta[i] = theta[i] - k.lr * mi / (std::sqrt(vi) + k.eps);
  }
}

void adam_update(float* theta, const float* g, float* m, float* v, Eigen::Index n,
                 const AdamScalars& k) {
  const std::size_t un = static_cast<std::size_t>(n);
  if (k.scaled) {
    adam_update<true>(theta, g, m, v, un, k);
  } else {
    adam_update<false>(theta, g, m, v, un, k);
  }
}

}  // namespace

void Adam::step(Mlp& net, const Mlp::Gradients& g) {
  PINBALL_DCHECK(net.sizes() == sizes_);
  PINBALL_DCHECK_EQ(g.w.size(), m_.w.size());
  ++t_;
  beta1_pow_ *= config_.beta1;
  beta2_pow_ *= config_.beta2;
  const bool clip = config_.max_grad_norm > 0;
  last_norm_ = clip ? g.norm() : 0;
  AdamScalars k{};
  k.b1 = static_cast<float>(config_.beta1);
  k.c1 = static_cast<float>(1 - config_.beta1);
  k.b2 = static_cast<float>(config_.beta2);
  k.c2 = static_cast<float>(1 - config_.beta2);
  const double root2 = std::sqrt(1 - beta2_pow_);
  k.lr = static_cast<float>(config_.lr * root2 / (1 - beta1_pow_));
  k.eps = static_cast<float>(config_.eps * root2);
  k.scaled = clip && last_norm_ > config_.max_grad_norm;
  k.scale = k.scaled ? static_cast<float>(config_.max_grad_norm / last_norm_) : 1.0f;
  for (int l = 0; l < net.layers(); ++l) {
    const std::size_t li = static_cast<std::size_t>(l);
    MatrixF& w = net.weight(l);
    VectorF& b = net.bias(l);
    PINBALL_DCHECK_EQ(g.w[li].size(), w.size());
    PINBALL_DCHECK_EQ(g.b[li].size(), b.size());
    adam_update(w.data(), g.w[li].data(), m_.w[li].data(), v_.w[li].data(), w.size(), k);
    adam_update(b.data(), g.b[li].data(), m_.b[li].data(), v_.b[li].data(), b.size(), k);
  }
}

void Adam::save(BinaryWriter& w) const {
  w.u64(t_);
  w.f64(beta1_pow_);
  w.f64(beta2_pow_);
  w.u32(static_cast<std::uint32_t>(sizes_.size()));
  for (int s : sizes_) w.u32(static_cast<std::uint32_t>(s));
  for (std::size_t l = 0; l < m_.w.size(); ++l) {
    write_floats(w, m_.w[l]);
    write_floats(w, m_.b[l]);
    write_floats(w, v_.w[l]);
    write_floats(w, v_.b[l]);
  }
}

void Adam::load(BinaryReader& r, const Mlp& net) {
  const std::uint64_t t = r.u64();
  const double p1 = r.f64(), p2 = r.f64();
  if (!(p1 >= 0 && p1 <= 1 && p2 >= 0 && p2 <= 1)) r.fail("optimiser state");
  const std::vector<int> sizes = read_sizes(r, 2);
  if (sizes != net.sizes()) r.fail("optimiser state for another network shape");
  Mlp::Gradients m(net), v(net);
  for (std::size_t l = 0; l < m.w.size(); ++l) {
    read_floats(r, m.w[l]);
    read_floats(r, m.b[l]);
    read_floats(r, v.w[l]);
    read_floats(r, v.b[l]);
  }
  t_ = t;
  beta1_pow_ = p1;
  beta2_pow_ = p2;
  last_norm_ = 0;
  sizes_ = sizes;
  m_ = std::move(m);
  v_ = std::move(v);
}

}  // namespace pinball
