// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// dqn's network (rl/mlp.hpp) at the shipped arcade size, 36-128-128-10: acting (batch 1),
// a batch forward, and one whole training step (forward_train, backward, Adam) at batch 64.
#include <benchmark/benchmark.h>

#include "pinball/rl/mlp.hpp"

namespace {

using pinball::Mlp;

Mlp make_net() {
  pinball::Rng rng(1);
  return Mlp({36, 128, 128, 10}, rng);
}

pinball::MatrixF inputs(int batch) {
  pinball::MatrixF x(36, batch);
  pinball::Rng rng(2);
  for (int j = 0; j < batch; ++j)
    for (int i = 0; i < 36; ++i) x(i, j) = static_cast<float>(rng.uniform(-1, 1));
  return x;
}

void BM_MlpForward(benchmark::State& state) {
  const Mlp net = make_net();
  const auto batch = static_cast<int>(state.range(0));
  const pinball::MatrixF x = inputs(batch);
  pinball::MatrixF y;
  Mlp::Workspace ws;
  for (auto _ : state) {
    net.forward(x, y, ws);
    benchmark::DoNotOptimize(y.data());
  }
}
BENCHMARK(BM_MlpForward)->Arg(1)->Arg(64);

void BM_MlpTrainStep(benchmark::State& state) {
  Mlp net = make_net();
  const pinball::MatrixF x = inputs(64);
  pinball::MatrixF dout = pinball::MatrixF::Constant(10, 64, 0.01f);
  Mlp::Workspace ws;
  Mlp::Gradients g(net);
  pinball::AdamConfig c;
  c.lr = 1e-6;
  c.max_grad_norm = 10;
  pinball::Adam adam(net, c);
  for (auto _ : state) {
    net.forward_train(x, ws);
    g.set_zero();
    net.backward(dout, ws, g);
    adam.step(net, g);
    benchmark::DoNotOptimize(net.weight(0).data());
  }
}
BENCHMARK(BM_MlpTrainStep);

}  // namespace
