// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The multilayer perceptron and Adam (pinball/rl/mlp.hpp): gradients against finite
// differences, bit-exact determinism (seeds, batches, save/load, resumed training), and Adam
// learning a curve.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "pinball/core/check.hpp"
#include "pinball/core/hash.hpp"
#include "pinball/core/rng.hpp"
#include "pinball/rl/binary_io.hpp"
#include "pinball/rl/mlp.hpp"

namespace pinball {
namespace mlp_testing {
namespace {

MatrixF random_matrix(int rows, int cols, Rng& rng, double lo = -1, double hi = 1) {
  MatrixF m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(lo, hi));
  return m;
}

template <class A, class B>
bool same_bits(const A& a, const B& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(float)) == 0;
}

bool same_net(const Mlp& a, const Mlp& b) {
  if (a.sizes() != b.sizes()) return false;
  for (int l = 0; l < a.layers(); ++l)
    if (!same_bits(a.weight(l), b.weight(l)) || !same_bits(a.bias(l), b.bias(l))) return false;
  return true;
}

// The network's function in double from its (float) parameters, layer by layer; `z` gets
// every hidden pre-activation.
using MatrixD = Eigen::MatrixXd;
MatrixD reference(const std::vector<MatrixD>& w, const std::vector<Eigen::VectorXd>& b,
                  const MatrixD& x, std::vector<double>* z = nullptr) {
  MatrixD a = x;
  for (std::size_t l = 0; l < w.size(); ++l) {
    MatrixD y = w[l] * a;
    y.colwise() += b[l];
    if (l + 1 < w.size()) {
      if (z) z->insert(z->end(), y.data(), y.data() + y.size());
      y = y.cwiseMax(0.0);
    }
    a = y;
  }
  return a;
}

// The test loss: L = sum over outputs and samples of r y + y^2 / 2, so dL/dy = r + y.
double loss(const MatrixD& y, const MatrixD& r) {
  return (r.cwiseProduct(y)).sum() + 0.5 * y.squaredNorm();
}

// One regression step on a batch: 0.5 * mean squared error. Returns the loss.
double train_step(Mlp& net, Adam& adam, const MatrixF& x, const MatrixF& t, Mlp::Workspace& ws,
                  Mlp::Gradients& g) {
  net.forward_train(x, ws);
  const MatrixF err = ws.output() - t;
  const MatrixF dout = err / static_cast<float>(x.cols());
  g.set_zero();
  net.backward(dout, ws, g);
  adam.step(net, g);
  return 0.5 * err.squaredNorm() / static_cast<double>(x.cols());
}

}  // namespace
}  // namespace mlp_testing

using namespace mlp_testing;

TEST(Mlp, GradientsMatchFiniteDifferences) {
  Rng rng(7);
  Mlp net({5, 7, 6, 3}, rng);
  for (int l = 0; l < net.layers(); ++l)
    net.bias(l) = random_matrix(static_cast<int>(net.bias(l).size()), 1, rng, -0.3, 0.3);
  const int batch = 4;
  const MatrixF x = random_matrix(5, batch, rng);
  const MatrixF r = random_matrix(3, batch, rng);

  std::vector<MatrixD> w;
  std::vector<Eigen::VectorXd> b;
  for (int l = 0; l < net.layers(); ++l) {
    w.push_back(net.weight(l).cast<double>());
    b.push_back(net.bias(l).cast<double>());
  }
  const MatrixD xd = x.cast<double>(), rd = r.cast<double>();
  // Finite differences of h = 1e-6 never cross a ReLU kink this far from one.
  std::vector<double> z;
  const MatrixD yd = reference(w, b, xd, &z);
  for (double v : z) ASSERT_GT(std::abs(v), 1e-3) << "a pre-activation sits on a kink";

  Mlp::Workspace ws;
  net.forward_train(x, ws);
  // The float forward pass is the layers' math.
  ASSERT_EQ(ws.output().rows(), 3);
  ASSERT_EQ(ws.output().cols(), batch);
  EXPECT_LT((ws.output().cast<double>() - yd).cwiseAbs().maxCoeff(), 1e-5);

  const MatrixF dout = r + ws.output();
  Mlp::Gradients g(net);
  net.backward(dout, ws, g);

  const double h = 1e-6;
  int checked = 0, nonzero = 0;
  auto check = [&](double& p, float analytic, const std::string& what) {
    const double keep = p;
    p = keep + h;
    const double up = loss(reference(w, b, xd), rd);
    p = keep - h;
    const double down = loss(reference(w, b, xd), rd);
    p = keep;
    const double numeric = (up - down) / (2 * h);
    const double tol = 1e-2 * std::max(std::abs(numeric), std::abs(double{analytic})) + 1e-5;
    EXPECT_NEAR(analytic, numeric, tol) << what;
    ++checked;
    if (std::abs(numeric) > 1e-3) ++nonzero;
  };
  for (int l = 0; l < net.layers(); ++l) {
    const std::size_t li = static_cast<std::size_t>(l);
    for (Eigen::Index i = 0; i < w[li].rows(); ++i)
      for (Eigen::Index j = 0; j < w[li].cols(); ++j)
        check(w[li](i, j), g.w[li](i, j),
              "W" + std::to_string(l) + "(" + std::to_string(i) + "," + std::to_string(j) + ")");
    for (Eigen::Index i = 0; i < b[li].size(); ++i)
      check(b[li](i), g.b[li](i), "b" + std::to_string(l) + "(" + std::to_string(i) + ")");
  }
  EXPECT_EQ(checked, static_cast<int>(net.parameter_count()));
  EXPECT_GT(nonzero, checked / 2);  // the check compared real gradients, not dead units

  // backward() adds: a second call doubles the gradients.
  Mlp::Gradients g2 = g;
  net.backward(dout, ws, g2);
  for (int l = 0; l < net.layers(); ++l) {
    const std::size_t li = static_cast<std::size_t>(l);
    EXPECT_LT((g2.w[li] - 2 * g.w[li]).cwiseAbs().maxCoeff(), 1e-5);
    EXPECT_LT((g2.b[li] - 2 * g.b[li]).cwiseAbs().maxCoeff(), 1e-5);
  }
}

TEST(Mlp, SameSeedSameBitsDifferentSeedDifferent) {
  const std::vector<int> sizes{60, 256, 256, 8};
  Rng r1(42), r2(42), r3(43);
  const Mlp a(sizes, r1), b(sizes, r2), c(sizes, r3);
  EXPECT_TRUE(same_net(a, b));
  EXPECT_EQ(r1.state(), r2.state());
  for (int l = 0; l < a.layers(); ++l) EXPECT_FALSE(same_bits(a.weight(l), c.weight(l))) << l;

  // He-uniform: within sqrt(6 / fan_in), spread over the range; biases 0.
  EXPECT_EQ(a.parameter_count(), std::size_t{60 * 256 + 256 + 256 * 256 + 256 + 256 * 8 + 8});
  for (int l = 0; l < a.layers(); ++l) {
    const double bound = std::sqrt(6.0 / a.sizes()[static_cast<std::size_t>(l)]);
    EXPECT_LE(a.weight(l).cwiseAbs().maxCoeff(), bound);
    EXPECT_GT(a.weight(l).cwiseAbs().maxCoeff(), 0.9 * bound);
    EXPECT_EQ(a.bias(l).cwiseAbs().maxCoeff(), 0.0f);
  }

  // The same bits on every machine: a pinned hash of the weights and of a forward pass.
  Hasher hw, hy;
  for (int l = 0; l < a.layers(); ++l)
    hw.add_bytes(a.weight(l).data(), static_cast<std::size_t>(a.weight(l).size()) * 4);
  Rng rx(5);
  const MatrixF x = random_matrix(60, 7, rx);
  MatrixF y;
  Mlp::Workspace ws;
  a.forward(x, y, ws);
  hy.add_bytes(y.data(), static_cast<std::size_t>(y.size()) * 4);
  EXPECT_EQ(hw.value(), 0xbf35961c9c0708f3ull);
  EXPECT_EQ(hy.value(), 0x02ce7445102cf8e2ull);
}

TEST(Mlp, RejectsBadSizes) {
  Rng rng(1);
  EXPECT_THROW(Mlp({4}, rng), UserError);
  EXPECT_THROW(Mlp({4, 0, 2}, rng), UserError);
  EXPECT_THROW(Mlp({4, 4097, 2}, rng), UserError);
  EXPECT_THROW(Mlp(std::vector<int>(9, 3), rng), UserError);
  EXPECT_NO_THROW(Mlp(std::vector<int>(8, 3), rng));
  EXPECT_NO_THROW(Mlp({1, 1}, rng));
}

TEST(Mlp, SaveLoadRoundTripIsBitExactAndDamageIsAUserError) {
  Rng rng(11);
  Mlp net({5, 7, 6, 3}, rng);
  for (int l = 0; l < net.layers(); ++l)
    net.bias(l) = random_matrix(static_cast<int>(net.bias(l).size()), 1, rng);
  BinaryWriter w;
  net.save(w);
  const std::string bytes = w.bytes();
  EXPECT_EQ(bytes.size(), 4 * (1 + 4 + net.parameter_count()));

  BinaryReader r(bytes, "net");
  const Mlp back = Mlp::load(r);
  EXPECT_EQ(r.remaining(), 0u);
  EXPECT_TRUE(same_net(net, back));
  BinaryWriter w2;
  back.save(w2);
  EXPECT_EQ(w2.bytes(), bytes);
  Mlp::Workspace ws;
  const MatrixF x = random_matrix(5, 3, rng);
  MatrixF y1, y2;
  net.forward(x, y1, ws);
  back.forward(x, y2, ws);
  EXPECT_TRUE(same_bits(y1, y2));

  // Every truncation.
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    BinaryReader t(bytes.data(), n, "net");
    EXPECT_THROW(Mlp::load(t), UserError) << n << " bytes";
  }
  // Nonsense sizes: counts, widths, and sizes whose weights the bytes cannot hold (refused
  // before allocating).
  auto with_sizes = [](const std::vector<std::uint32_t>& header) {
    BinaryWriter b;
    for (std::uint32_t v : header) b.u32(v);
    b.raw("0123456789abcdef", 16);
    return b.bytes();
  };
  for (const auto& header :
       std::vector<std::vector<std::uint32_t>>{{0},
                                               {1, 5},
                                               {9, 2, 2, 2, 2, 2, 2, 2, 2, 2},
                                               {0xffffffffu, 1, 1},
                                               {3, 5, 0, 3},
                                               {3, 5, 4097, 3},
                                               {2, 0xffffffffu, 1},
                                               {8, 4096, 4096, 4096, 4096, 4096, 4096, 4096, 4096},
                                               {2, 2, 3}}) {
    const std::string b = with_sizes(header);
    BinaryReader t(b, "net");
    EXPECT_THROW(Mlp::load(t), UserError) << header.size() << " words";
  }
  try {
    BinaryReader t(bytes.data(), 10, "agent.bin");
    Mlp::load(t);
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("agent.bin"), std::string::npos) << e.what();
  }
}

TEST(Mlp, AdamFitsASine) {
  Rng rng(3);
  Mlp net({1, 32, 32, 1}, rng);
  AdamConfig cfg;
  cfg.lr = 3e-3;
  Adam adam(net, cfg);
  Mlp::Workspace ws;
  Mlp::Gradients g(net);
  // A fixed grid over [-3, 3] for judging.
  const int n_grid = 121;
  MatrixF grid(1, n_grid), truth(1, n_grid);
  for (int i = 0; i < n_grid; ++i) {
    grid(0, i) = static_cast<float>(-3 + 6.0 * i / (n_grid - 1));
    truth(0, i) = std::sin(grid(0, i));
  }
  auto grid_mse = [&] {
    MatrixF y;
    net.forward(grid, y, ws);
    return (y - truth).squaredNorm() / n_grid;
  };
  const double before = grid_mse();
  EXPECT_GT(before, 0.1);
  // 2000 steps, then 500 at a tenth of the rate (set_lr) to settle the minibatch noise.
  MatrixF x(1, 64), t(1, 64);
  for (int step = 0; step < 2500; ++step) {
    if (step == 2000) adam.set_lr(cfg.lr / 10);
    for (int j = 0; j < 64; ++j) {
      x(0, j) = static_cast<float>(rng.uniform(-3, 3));
      t(0, j) = std::sin(x(0, j));
    }
    train_step(net, adam, x, t, ws, g);
  }
  EXPECT_EQ(adam.steps(), 2500u);
  const double after = grid_mse();
  EXPECT_LT(after, 2e-3) << "before " << before;
}

TEST(Mlp, AdamResumesBitExactly) {
  Rng init(9);
  Mlp net({3, 16, 16, 2}, init);
  AdamConfig cfg;
  cfg.lr = 1e-2;
  cfg.max_grad_norm = 0.5;  // exercised: the early gradients are larger
  Adam adam(net, cfg);
  Mlp::Workspace ws;
  Mlp::Gradients g(net);
  Rng data(21);
  auto batch = [&](MatrixF& x, MatrixF& t) {
    x = random_matrix(3, 32, data);
    t.resize(2, 32);
    for (int j = 0; j < 32; ++j) {
      t(0, j) = x(0, j) * x(1, j);
      t(1, j) = std::abs(x(2, j)) - 0.5f;
    }
  };
  MatrixF x, t;
  bool clipped = false;
  for (int i = 0; i < 20; ++i) {
    batch(x, t);
    train_step(net, adam, x, t, ws, g);
    clipped = clipped || adam.last_grad_norm() > cfg.max_grad_norm;
  }
  EXPECT_TRUE(clipped);
  BinaryWriter w;
  net.save(w);
  adam.save(w);
  const Rng data_at_save = data;

  for (int i = 0; i < 30; ++i) {
    batch(x, t);
    train_step(net, adam, x, t, ws, g);
  }

  BinaryReader r(w.bytes(), "checkpoint");
  Mlp net2 = Mlp::load(r);
  Adam adam2(net2, cfg);
  adam2.load(r, net2);
  EXPECT_EQ(r.remaining(), 0u);
  EXPECT_EQ(adam2.steps(), 20u);
  data = data_at_save;
  Mlp::Workspace ws2;
  Mlp::Gradients g2(net2);
  for (int i = 0; i < 30; ++i) {
    batch(x, t);
    train_step(net2, adam2, x, t, ws2, g2);
  }
  EXPECT_TRUE(same_net(net, net2));
  BinaryWriter wa, wb;
  adam.save(wa);
  adam2.save(wb);
  EXPECT_EQ(wa.bytes(), wb.bytes());
  // The same bits in every build: a pinned hash of the trained network and optimiser.
  BinaryWriter all;
  net.save(all);
  adam.save(all);
  Hasher h;
  h.add_bytes(all.bytes().data(), all.bytes().size());
  EXPECT_EQ(h.value(), 0x36b1d7cedd3f05d0ull);

  // The optimiser's state belongs to one shape of network, and damage is a UserError.
  Rng other(1);
  const Mlp wrong({3, 16, 15, 2}, other);
  {
    BinaryReader ra(wa.bytes(), "opt");
    Adam a(wrong, cfg);
    EXPECT_THROW(a.load(ra, wrong), UserError);
  }
  for (std::size_t n : {std::size_t{0}, std::size_t{7}, std::size_t{30}, wa.bytes().size() - 1}) {
    BinaryReader ra(wa.bytes().data(), n, "opt");
    Adam a(net, cfg);
    EXPECT_THROW(a.load(ra, net), UserError) << n;
  }
}

TEST(Mlp, ClippingScalesTheGradient) {
  Rng init(4);
  Mlp net({4, 8, 3}, init);
  Mlp::Gradients g(net);
  Rng rg(5);
  for (auto& m : g.w) m = random_matrix(static_cast<int>(m.rows()), static_cast<int>(m.cols()), rg);
  for (auto& v : g.b) v = random_matrix(static_cast<int>(v.size()), 1, rg);
  const double norm = g.norm();
  ASSERT_GT(norm, 1.0);
  AdamConfig clip;
  clip.max_grad_norm = 1.0;
  // Clipping to 1 is the same step as the gradient scaled to norm 1 unclipped.
  Mlp a = net, b = net;
  Adam ca(a, clip), cb(b, AdamConfig{});
  Mlp::Gradients scaled = g;
  const float s = static_cast<float>(1.0 / norm);
  for (auto& m : scaled.w) m *= s;
  for (auto& v : scaled.b) v *= s;
  for (int i = 0; i < 3; ++i) {
    ca.step(a, g);
    cb.step(b, scaled);
  }
  EXPECT_DOUBLE_EQ(ca.last_grad_norm(), norm);
  EXPECT_TRUE(same_net(a, b));
  EXPECT_FALSE(same_net(a, net));
}

TEST(Mlp, BatchForwardEqualsPerSampleForward) {
  Rng rng(17);
  for (const std::vector<int>& sizes :
       {std::vector<int>{13, 37, 9, 5}, std::vector<int>{60, 256, 256, 8},
        std::vector<int>{3, 1, 2}, std::vector<int>{6, 4}}) {
    Mlp net(sizes, rng);
    for (int l = 0; l < net.layers(); ++l)
      net.bias(l) = random_matrix(static_cast<int>(net.bias(l).size()), 1, rng, -0.1, 0.1);
    Mlp::Workspace ws;  // one workspace for every batch size, as an agent would
    for (int batch : {1, 2, 3, 4, 5, 7, 8, 9, 64, 67}) {
      const MatrixF x = random_matrix(sizes.front(), batch, rng);
      MatrixF y;
      net.forward(x, y, ws);
      ASSERT_EQ(y.rows(), sizes.back());
      ASSERT_EQ(y.cols(), batch);
      for (int j = 0; j < batch; ++j) {
        std::vector<float> one(static_cast<std::size_t>(sizes.back()));
        net.forward(x.col(j).data(), one.data(), ws);
        EXPECT_EQ(std::memcmp(one.data(), y.col(j).data(), one.size() * sizeof(float)), 0)
            << "sizes[1] " << sizes[1] << " batch " << batch << " column " << j;
      }
      net.forward_train(x, ws);
      EXPECT_TRUE(same_bits(ws.output(), y)) << "batch " << batch;
    }
  }
}

}  // namespace pinball
