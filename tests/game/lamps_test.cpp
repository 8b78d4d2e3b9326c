// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Game::update_lamps skips its work while what the lamps read has not changed since it last
// ran. A game whose lamps are worked out afresh every tick (a restore of its own state, which
// forgets what they were worked out from, before each tick) lights the same lamps and emits
// the same lamp events, tick by tick, as one left to skip.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "../test_tables.hpp"
#include "pinball/core/rng.hpp"
#include "pinball/game/game.hpp"

namespace pinball {
namespace lamps_testing {

std::vector<Event> lamp_events(const Game& g) {
  std::vector<Event> out;
  for (const Event& e : g.events()) {
    if (e.kind == EventKind::kLamp) out.push_back(e);
  }
  return out;
}

TEST(Lamps, SkippingUnchangedInputsLightsWhatWorkingThemOutAfreshLights) {
  // The arcade with a lamp more for every rollover and drop target in a group (`member:`
  // lamps, which no shipped table has), so the groups' progress lights lamps too.
  TableSpec t = load_table(testing_support::shipped("arcade"));
  auto add_member_lamp = [&t](const std::string& name, const Vec2& at) {
    LampSpec l;
    l.name = "member " + name;
    l.centre = at;
    l.shows = "member:" + name;
    t.lamps.push_back(l);
  };
  for (const RolloverSpec& r : t.rollovers) {
    if (!r.group.empty()) add_member_lamp(r.name, r.centre);
  }
  for (const DropTargetSpec& d : t.drop_targets) {
    if (!d.group.empty()) add_member_lamp(d.name, (d.a + d.b) / 2);
  }
  resolve_spec(t);
  ASSERT_GT(t.lamps.size(), 12u);
  Game skipping(t, 11), afresh(t, 11);
  Rng inputs(5);
  std::set<int> changed;  // the lamps that went on or off
  // 300 s of play in windows of 6 s: in one of three the ball is put over the rollovers in
  // turn (the lanes, the multiplier and the skill shot light), in the others a random flipper
  // every 8 ticks and now and then a nudge play it out (the saver, tilt, game over).
  for (int tick = 0; tick < 300000; ++tick) {
    if (skipping.game_over()) {
      skipping.new_game(static_cast<std::uint64_t>(tick));
      afresh.new_game(static_cast<std::uint64_t>(tick));
    }
    if (skipping.waiting_for_launch()) {
      skipping.launch();
      afresh.launch();
    }
    const bool lanes = (tick / 6000) % 3 == 0;
    if (lanes && tick % 300 == 150 && skipping.ball_in_play()) {
      const RolloverSpec& r =
          t.rollovers[static_cast<std::size_t>(tick / 300) % t.rollovers.size()];
      for (Game* g : {&skipping, &afresh}) {
        g->world().place_ball(r.centre + Vec2(0, r.radius + 0.01), Vec2(0, -0.3));
      }
    } else if (!lanes && tick % 8 == 0) {
      const int side = static_cast<int>(inputs.below(2));
      const bool up = inputs.below(2) == 1;
      const int nudge = inputs.below(100) == 0 ? static_cast<int>(inputs.below(3)) : -1;
      for (Game* g : {&skipping, &afresh}) {
        g->press(side, up);
        if (nudge >= 0) g->nudge(nudge);
      }
    }
    afresh.restore(afresh.snapshot());
    skipping.clear_events();
    afresh.clear_events();
    skipping.step();
    afresh.step();
    const std::vector<Event> a = lamp_events(skipping), b = lamp_events(afresh);
    ASSERT_EQ(a.size(), b.size()) << "tick " << tick;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].index, b[i].index) << "tick " << tick;
      ASSERT_EQ(a[i].on, b[i].on) << "tick " << tick;
    }
    for (const Event& e : a) changed.insert(e.index);
    for (int i = 0; i < static_cast<int>(t.lamps.size()); ++i) {
      ASSERT_EQ(skipping.lamp_lit(i), afresh.lamp_lit(i)) << "lamp " << i << ", tick " << tick;
    }
    ASSERT_EQ(skipping.score(), afresh.score()) << "tick " << tick;
  }
  // Most lamps of the ball's own rules went on or off (not 5x nor shoot again, say); the
  // progress lamps (lock, multiball, kickback, modes) are tested in progress_test.cpp.
  std::size_t own = 0, own_changed = 0;
  for (std::size_t i = 0; i < t.lamps.size(); ++i) {
    using K = LampShows::Kind;
    const K k = t.lamps[i].lit_by.kind;
    if (k == K::kLock || k == K::kMultiball || k == K::kKickback || k == K::kExtraLit ||
        k == K::kMode) {
      continue;
    }
    ++own;
    own_changed += changed.count(static_cast<int>(i));
  }
  EXPECT_GE(own_changed, own - 4) << own_changed << " of " << own;
}

// A restored state is worked out afresh: a snapshot whose lamps say other than its rules (as
// one read from bytes may) shows its rules' lamps after the next step, with the events.
TEST(Lamps, ARestoredStatesLampsAreWorkedOutAgain) {
  const TableSpec t = load_table(testing_support::shipped("arcade"));
  Game g(t, 3);
  g.launch();
  for (int i = 0; i < 100; ++i) g.step();
  ASSERT_TRUE(g.ball_in_play());
  const Game::State right = g.snapshot();
  Game::State wrong = right;
  for (auto& lit : wrong.lamps) lit = lit ? 0 : 1;
  g.restore(wrong);
  g.step();
  int events = 0;
  for (const Event& e : g.events()) events += e.kind == EventKind::kLamp;
  EXPECT_EQ(events, static_cast<int>(t.lamps.size())) << "every lamp put right, each an event";
  for (std::size_t i = 0; i < t.lamps.size(); ++i) {
    EXPECT_EQ(g.lamp_lit(static_cast<int>(i)), right.lamps[i] != 0) << t.lamps[i].name;
  }
}

}  // namespace lamps_testing
}  // namespace pinball
