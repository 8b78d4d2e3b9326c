// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Snapshots of World, Game and Environment: a restored run continues bit-identically, and
// Cheat plans from the live game's exact snapshot.
#include <gtest/gtest.h>

#include <bit>

#include "../test_tables.hpp"
#include "pinball/core/check.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/cheat.hpp"
#include "pinball/rl/environment.hpp"
#include "pinball/rl/learner.hpp"

namespace pinball {
namespace {

using testing_support::shipped;

// What a game looks like after one tick, for comparing two runs tick by tick.
struct Tick {
  std::uint64_t hash;
  std::int64_t score;
  std::vector<EventKind> events;
  bool operator==(const Tick&) const = default;
};

// Plays `ticks` ticks from the game's current state with inputs drawn from `rng` (flipper
// presses and releases, a relaunch whenever a ball waits), recording each tick.
std::vector<Tick> play(Game& g, Rng& rng, int ticks) {
  std::vector<Tick> out;
  for (int i = 0; i < ticks && !g.game_over(); ++i) {
    g.clear_events();
    if (g.waiting_for_launch()) g.launch(rng.uniform());
    const std::uint64_t r = rng.below(40);
    if (r < 2) g.press(static_cast<int>(r), true);
    if (r >= 2 && r < 4) g.press(static_cast<int>(r - 2), false);
    g.step();
    Tick t{g.world().state_hash(), g.score(), {}};
    for (const Event& e : g.events()) t.events.push_back(e.kind);
    out.push_back(std::move(t));
  }
  return out;
}

// Snapshots are taken just after the moments that leave the most state behind (a rollover
// entered: the ball inside a sensor; a drop target down; a strike; a bonus paid; a ball
// saved), in a restored fresh Game of another seed each is played on for 800 ticks with the
// same inputs, and must match the original tick by tick.
TEST(Snapshot, RestoredGameContinuesBitIdenticallyOnEveryShippedTable) {
  for (const char* name : {"single", "composite", "arcade"}) {
    const TableSpec t = load_table(shipped(name));
    Game a(t, 7, 3);
    Rng inputs(11);
    struct Point {
      std::size_t at;
      Game::State state;
      Rng inputs;
    };
    std::vector<Point> points;
    std::vector<Tick> run;
    int with_drop_down = 0;
    while (run.size() < 60000 && !a.game_over()) {
      const std::vector<Tick> one = play(a, inputs, 1);
      run.push_back(one.at(0));
      bool marked = false;
      for (const EventKind k : run.back().events) {
        marked |= k == EventKind::kRollover || k == EventKind::kDropTarget ||
                  k == EventKind::kFlipperStrike || k == EventKind::kBonus ||
                  k == EventKind::kBallSaved;
      }
      if (marked && points.size() < 40 && (points.empty() || run.size() > points.back().at + 900)) {
        points.push_back(Point{run.size(), a.snapshot(), inputs});
        for (std::uint8_t up : points.back().state.world.drop_up) with_drop_down += up == 0;
      }
    }
    ASSERT_GE(points.size(), 10u) << name;
    if (std::string(name) == "arcade") {
      EXPECT_GT(with_drop_down, 0);
    }
    Game b(t, 999, 3);  // another seed: restore() must replace all of its state
    for (const Point& pt : points) {
      b.restore(pt.state);
      EXPECT_TRUE(b.snapshot() == pt.state) << name;
      Rng again = pt.inputs;
      const std::vector<Tick> replayed = play(b, again, 800);
      const std::size_t n = std::min(replayed.size(), run.size() - pt.at);
      ASSERT_GT(n, 0u);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_TRUE(replayed[i] == run[pt.at + i])
            << name << ": snapshot at tick " << pt.at << " drifted after " << i << " ticks";
      }
    }
  }
}

TEST(Snapshot, SnapshotsDifferWhenTheStateDiffers) {
  const TableSpec t = load_table(shipped("arcade"));
  Game g(t, 3, 3);
  g.launch();
  const Game::State s0 = g.snapshot();
  g.step();
  EXPECT_FALSE(g.snapshot() == s0);  // the ball moved
  g.restore(s0);
  EXPECT_TRUE(g.snapshot() == s0);
  g.world().set_drop_target(0, false);
  EXPECT_FALSE(g.snapshot() == s0);  // a drop target is down
  g.restore(s0);
  g.press(kLeft, true);
  EXPECT_FALSE(g.snapshot() == s0);  // a flipper is up
}

TEST(Snapshot, RestoringAnotherTablesSnapshotIsRefused) {
  Game arcade(load_table(shipped("arcade")), 1, 3);
  Game single(load_table(shipped("single")), 1, 3);
  EXPECT_THROW(single.restore(arcade.snapshot()), UserError);
  EXPECT_THROW(single.world().restore(arcade.world().snapshot()), UserError);
}

TEST(Snapshot, RestoredEnvironmentContinuesBitIdentically) {
  const TableSpec t = load_table(shipped("composite"));
  Environment a(t), b(t);
  Rng acts(5);
  TimeStep ts = a.reset(42);
  for (int i = 0; i < 5 && !a.done(); ++i) ts = a.step(static_cast<int>(acts.below(2)));
  ASSERT_FALSE(a.done());
  const Environment::State snap = a.snapshot();
  const Rng acts_at_snap = acts;
  std::vector<std::pair<double, int>> first, second;
  while (!a.done()) {
    ts = a.step(static_cast<int>(acts.below(2)));
    first.emplace_back(ts.reward, ts.ticks);
  }
  b.reset(7);  // another ball in flight: restore() replaces it
  b.restore(snap);
  EXPECT_TRUE(b.snapshot() == snap);
  EXPECT_EQ(b.observation().game, &b.game());
  Rng again = acts_at_snap;
  while (!b.done()) {
    ts = b.step(static_cast<int>(again.below(2)));
    second.emplace_back(ts.reward, ts.ticks);
  }
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first, second);
  EXPECT_TRUE(a.snapshot() == b.snapshot());
}

std::string reason(const CheatAgent& c, const Observation& o) {
  OverlayInfo info;
  c.fill_overlay(o, info);
  return info.value_labels.at(0);
}

// The shot Cheat called, played out on a copy of the live game: the flip, then the game's
// steps while the ball is in play, `horizon_ticks` at most. Whether it came true: a hit whose
// body `wanted` (given the game) within the horizon.
template <typename Wanted>
bool shot_comes_true(const Environment& env, int horizon_ticks, Wanted wanted) {
  Game g = env.game();
  Environment::apply_action(g, kFlip);
  for (int s = 0; s <= horizon_ticks; ++s) {
    for (const Event& e : g.events()) {
      if (e.kind == EventKind::kHit && wanted(g, e.body)) return true;
    }
    g.clear_events();
    if (!g.ball_in_play()) break;
    g.step();
  }
  return false;
}

// On a jitter-free table Cheat's model is the game itself, so from an exact snapshot every
// shot it calls ("aim: target") must come true in play; planning from the ball alone (the
// old way: a fresh game, every drop target standing, the ball clock at zero) is wrong some
// of the time on the arcade table.
TEST(Snapshot, CheatPlansFromTheLiveGameAndItsShotsComeTrueWithoutJitter) {
  TableSpec t = load_table(shipped("arcade"));
  t.jitter = 0;
  CheatAgent exact(t), blind(t);
  exact.configure();
  blind.configure();
  const int horizon_ticks = static_cast<int>(1.2 / t.time_step);
  int called = 0, came_true = 0, disagreements = 0;
  Environment env(t);
  for (int ball = 0; ball < 40; ++ball) {
    TimeStep ts = env.reset(derive_seed(9, static_cast<std::uint64_t>(ball)));
    while (!env.done()) {
      const Observation& o = ts.observation;
      ASSERT_EQ(o.game, &env.game());
      const int a = exact.act(o);
      Observation bare = o;
      bare.game = nullptr;
      if (blind.act(bare) != a) ++disagreements;
      if (reason(exact, o) == "reason: aim: target") {
        ++called;
        // A target that is no member, or a member not marked yet.
        came_true += shot_comes_true(env, horizon_ticks, [&](const Game& g, int body) {
          const int bit = g.composite_bit(body);
          return bit < 0 || !(o.composite & (1u << bit));
        });
      }
      ts = env.step(a);
    }
  }
  ASSERT_GT(called, 20);
  EXPECT_EQ(came_true, called);
  EXPECT_GT(disagreements, 0);
}

// On a sequential table ([[bonus]].order) the aware Cheat aims only at the next member in the
// order: without jitter its model is the game, so every shot it calls ("aim: target") strikes
// that member within the horizon; and it declines shots the blind Cheat takes. The order is not
// the members' file order, so bits and order differ.
TEST(Snapshot, AwareCheatOnASequentialTableCallsShotsOnlyAtTheNextMember) {
  TableSpec t = testing_support::sequential_composite("[\"middle\", \"right\", \"left\"]");
  t.jitter = 0;
  const std::vector<int> order = t.bonuses.at(0).order;
  ASSERT_EQ(order, (std::vector<int>{1, 2, 0}));
  auto aware = make_agent("cheat", t);
  auto blind = make_agent("cheat", t, {"composite_state=0"});
  const auto& exact = dynamic_cast<const CheatAgent&>(*aware);
  const int horizon_ticks = static_cast<int>(1.2 / t.time_step);
  int called = 0, called_later = 0, came_true = 0, disagreements = 0;
  Environment env(t);
  for (int ball = 0; ball < 40; ++ball) {
    TimeStep ts = env.reset(derive_seed(21, static_cast<std::uint64_t>(ball)));
    while (!env.done()) {
      const Observation& o = ts.observation;
      // The marked members are a prefix of the order.
      const int marked = std::popcount(o.composite);
      std::uint32_t prefix = 0;
      for (int k = 0; k < marked; ++k) prefix |= 1u << order[static_cast<std::size_t>(k)];
      ASSERT_EQ(o.composite, prefix);
      const int a = aware->act(o);
      if (blind->act(o) != a) ++disagreements;
      if (reason(exact, o) == "reason: aim: target") {
        ++called;
        if (o.composite != 0) ++called_later;
        const int next = order[static_cast<std::size_t>(marked)];
        came_true += shot_comes_true(env, horizon_ticks, [&](const Game& g, int body) {
          return g.composite_bit(body) == next;
        });
      }
      ts = env.step(a);
    }
  }
  ASSERT_GT(called, 10);
  EXPECT_GT(called_later, 0) << "shots at the second or third member were called too";
  EXPECT_EQ(came_true, called);
  EXPECT_GT(disagreements, 0);
}

}  // namespace
}  // namespace pinball
