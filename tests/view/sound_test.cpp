// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Sound without a sound card: the event-to-cue mapping, the synthesiser and mixer, the WAV
// of a session on the virtual clock (each cue heard within a frame of its event, levels that
// follow the impact speed, mute and volume 0 silent), the real binary's --wav, and the live
// mixer thread on ALSA's null device and on a device that does not exist.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <thread>

#include "../test_files.hpp"
#include "../test_tables.hpp"
#include "child.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/agent_controller.hpp"
#include "pinball/view/front_end.hpp"
#include "pinball/view/music.hpp"
#include "pinball/view/sound_cues.hpp"
#include "pinball/view/sound_output.hpp"
#include "pinball/view/sound_render.hpp"
#include "pinball/view/sound_synth.hpp"

namespace pinball::view {
namespace {

using testing_support::Child;
using testing_support::field;
using testing_support::shipped;

constexpr double kFrame = 1.0 / 60;

double rms(std::span<const std::int16_t> s) {
  double e = 0;
  for (std::int16_t v : s) e += static_cast<double>(v) * v;
  return s.empty() ? 0 : std::sqrt(e / static_cast<double>(s.size()));
}

bool all_zero(std::span<const std::int16_t> s) {
  return std::all_of(s.begin(), s.end(), [](std::int16_t v) { return v == 0; });
}

// The first stereo frame at or after `from` with a non-zero sample, or -1.
std::int64_t first_sound(std::span<const std::int16_t> s, std::int64_t from) {
  for (auto i = static_cast<std::size_t>(std::max<std::int64_t>(0, from)); 2 * i + 1 < s.size();
       ++i) {
    if (s[2 * i] != 0 || s[2 * i + 1] != 0) return static_cast<std::int64_t>(i);
  }
  return -1;
}

std::int64_t sample_of(double t) {
  return static_cast<std::int64_t>(std::llround(t * kSampleRate));
}

std::string tmp(const std::string& name) {
  return ::testing::TempDir() + "/sound_" + std::to_string(getpid()) + "_" + name;
}

using pinball_test::slurp;

// A WAV file's format and samples (the canonical 44-byte PCM layout ALSA writes).
struct Wav {
  int channels = 0, rate = 0, bits = 0;
  std::vector<std::int16_t> samples;
};
Wav parse_wav(const std::string& b) {
  Wav w;
  const auto u16 = [&](std::size_t i) {
    return static_cast<int>(static_cast<unsigned char>(b[i]) | static_cast<unsigned char>(b[i + 1])
                                                                   << 8);
  };
  const auto u32 = [&](std::size_t i) {
    return static_cast<std::uint32_t>(u16(i)) | static_cast<std::uint32_t>(u16(i + 2)) << 16;
  };
  if (b.size() < 44 || b.compare(0, 4, "RIFF") != 0 || b.compare(8, 4, "WAVE") != 0 ||
      b.compare(12, 4, "fmt ") != 0 || b.compare(36, 4, "data") != 0 || u16(20) != 1) {
    return w;
  }
  EXPECT_EQ(u32(4), b.size() - 8) << "RIFF length";
  w.channels = u16(22);
  w.rate = static_cast<int>(u32(24));
  w.bits = u16(34);
  const std::uint32_t n = u32(40);
  EXPECT_EQ(n, b.size() - 44) << "data length";
  w.samples.resize(n / 2);
  std::memcpy(w.samples.data(), b.data() + 44, w.samples.size() * 2);
  return w;
}

// An agent's session as `pinball watch --agent NAME --table single --seed SEED` builds it.
SessionOptions agent_session(const std::string& agent, std::uint64_t seed) {
  SessionOptions o;
  o.tables = {shipped("single")};
  o.seed = seed;
  o.agents = {agent};
  o.first_agent = agent;
  o.make_controller = [](const std::string& name, const TableSpec& t) {
    return std::make_unique<AgentController>(make_agent(name, t), t);
  };
  return o;
}

// --- the mapping -------------------------------------------------------------------------

TEST(SoundCues, EveryEventKindButLampsMakesASound) {
  const Game g(load_table(shipped("composite")), 1);
  int obstacle = -1;
  for (std::size_t b = 0; b < g.world().bodies().size(); ++b) {
    if (g.world().bodies()[b].kind == Body::Kind::kObstacle) obstacle = static_cast<int>(b);
  }
  ASSERT_GE(obstacle, 0);
  std::set<CueKind> heard;
  for (int k = 0; k <= static_cast<int>(EventKind::kTilt); ++k) {
    Event e;
    e.kind = static_cast<EventKind>(k);
    e.body = obstacle;
    e.points = 100;
    e.index = 1;
    e.on = true;
    e.speed = 2;
    e.value = 1000;
    e.at = Vec2(0.2, 0.5);
    CueState st;
    std::vector<SoundCue> cues;
    cues_for(e, g, 1.0, st, cues);
    if (e.kind == EventKind::kLamp) {
      EXPECT_TRUE(cues.empty()) << "lamps are seen, not heard";
      continue;
    }
    EXPECT_FALSE(cues.empty()) << to_string(e.kind);
    for (const SoundCue& c : cues) {
      EXPECT_GE(c.time, 1.0) << to_string(e.kind);
      EXPECT_GT(c.level, 0) << to_string(e.kind);
      EXPECT_LE(c.level, 1) << to_string(e.kind);
      heard.insert(c.kind);
    }
  }
  // Everything the issue names has its own sound.
  for (CueKind k : {CueKind::kFlipperUp, CueKind::kTarget, CueKind::kDropTarget, CueKind::kRollover,
                    CueKind::kLaunch, CueKind::kDrain, CueKind::kBonusTick, CueKind::kExtraBall,
                    CueKind::kTilt}) {
    EXPECT_TRUE(heard.count(k)) << to_string(k);
  }
}

TEST(SoundCues, ContactsSoundByTheBodyTheyTouch) {
  Body b;
  b.kind = Body::Kind::kObstacle;
  b.kick = 1.5;
  EXPECT_EQ(contact_cue_kind(b, true), CueKind::kBumper);
  EXPECT_EQ(contact_cue_kind(b, false), CueKind::kBumper) << "a bumper fires without points too";
  b.kick = 0;
  EXPECT_EQ(contact_cue_kind(b, true), CueKind::kTarget);
  EXPECT_EQ(contact_cue_kind(b, false), CueKind::kRubber) << "a guard post";
  b.kind = Body::Kind::kWall;
  EXPECT_EQ(contact_cue_kind(b, false), CueKind::kRubber);
  b.kick = 1;
  EXPECT_EQ(contact_cue_kind(b, false), CueKind::kSlingshot) << "a kicking wall";
  b.kind = Body::Kind::kArc;
  EXPECT_EQ(contact_cue_kind(b, true), CueKind::kSlingshot);
  b.kind = Body::Kind::kFlipper;
  EXPECT_EQ(contact_cue_kind(b, false), CueKind::kFlipperStrike);
}

// A pop bumper (an obstacle with a kick) on a table built here: the game's own contact
// events make bumper cues, panned by where it is.
TEST(SoundCues, APopBumperHitInTheGameSoundsAsABumper) {
  TableSpec t = testing_support::open_box();
  ObstacleSpec bumper = testing_support::make_obstacle(Vec2(0.8, 0.5), 0.04, 0.6);
  bumper.name = "bumper";
  bumper.kick = 1.5;
  bumper.points = 10;
  t.obstacles.push_back(bumper);
  Game g(t, 1);
  g.world().place_ball(Vec2(0.5, 0.5), Vec2(2, 0));
  CueState st;
  std::vector<SoundCue> cues;
  for (int i = 0; i < 400 && cues.empty(); ++i) {
    g.step();
    for (const Event& e : g.events()) cues_for(e, g, i * 0.001, st, cues);
    g.clear_events();
  }
  ASSERT_FALSE(cues.empty());
  EXPECT_EQ(cues[0].kind, CueKind::kBumper);
  EXPECT_GT(cues[0].pan, 0.3) << "the bumper is on the right";
}

TEST(SoundCues, FlippersPanBySideAndAnAgentsReleaseFollowsItsPress) {
  const Game g(load_table(shipped("single")), 1);
  CueState st;
  std::vector<SoundCue> c;
  Event e;
  e.kind = EventKind::kFlipper;
  for (int side = 0; side < 2; ++side) {
    e.index = side;
    e.at = g.table().flippers[static_cast<std::size_t>(side)].pivot;
    e.on = true;
    cues_for(e, g, 2.0, st, c);
    e.on = false;
    cues_for(e, g, 2.0, st, c);  // same tick: an agent's flip
    e.on = true;
    cues_for(e, g, 3.0, st, c);
    e.on = false;
    cues_for(e, g, 3.5, st, c);  // held half a second: a person's
  }
  ASSERT_EQ(c.size(), 8u);
  for (int side = 0; side < 2; ++side) {
    const SoundCue* s = &c[static_cast<std::size_t>(4 * side)];
    EXPECT_EQ(s[0].kind, CueKind::kFlipperUp);
    EXPECT_EQ(s[1].kind, CueKind::kFlipperDown);
    EXPECT_DOUBLE_EQ(s[1].time, 2.0 + kAgentReleaseDelay);
    EXPECT_DOUBLE_EQ(s[3].time, 3.5) << "a person's release sounds when it happens";
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s[i].pan < 0, side == 0) << side;
  }
}

TEST(SoundCues, LevelsGrowWithImpactSpeed) {
  double prev = -1;
  for (double v = 0.05; v <= 3.0; v += 0.05) {
    const double l = impact_level(v, 3.0);
    EXPECT_GT(l, prev) << v;
    prev = l;
  }
  EXPECT_FLOAT_EQ(impact_level(6, 3), 1.0f);
  const Game g(load_table(shipped("single")), 1);
  int target = -1;
  for (std::size_t b = 0; b < g.world().bodies().size(); ++b) {
    if (g.world().bodies()[b].points > 0) target = static_cast<int>(b);
  }
  ASSERT_GE(target, 0);
  for (EventKind kind : {EventKind::kHit, EventKind::kContact}) {
    std::vector<double> levels;
    for (double speed : {0.5, 1.5, 3.0}) {
      Event e;
      e.kind = kind;
      e.body = target;
      e.speed = speed;
      CueState st;
      std::vector<SoundCue> c;
      cues_for(e, g, 0, st, c);
      ASSERT_EQ(c.size(), 1u) << to_string(kind) << " " << speed;
      levels.push_back(c[0].level);
    }
    EXPECT_LT(levels[0], levels[1]) << to_string(kind);
    EXPECT_LT(levels[1], levels[2]) << to_string(kind);
  }
}

TEST(SoundCues, SlowContactsAreSilentAndFastOnesRateLimited) {
  const Game g(load_table(shipped("single")), 1);
  Event e;
  e.kind = EventKind::kContact;
  e.body = 0;  // a wall
  e.speed = kRubberMinSpeed / 2;
  CueState st;
  std::vector<SoundCue> c;
  cues_for(e, g, 1.0, st, c);
  EXPECT_TRUE(c.empty()) << "rolling along a wall is silent";
  e.speed = 2;
  cues_for(e, g, 1.0, st, c);
  cues_for(e, g, 1.0 + kRubberMinGap / 2, st, c);
  cues_for(e, g, 1.0 + kRubberMinGap * 1.5, st, c);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].kind, CueKind::kRubber);
  EXPECT_LT(c[0].level, 0.5f) << "kept quiet";
}

TEST(SoundCues, TheEndOfBallBonusCountsUpInTicksOverAboutASecond) {
  const Game g(load_table(shipped("single")), 1);
  Event e;
  e.kind = EventKind::kEndBonus;
  e.value = 5000;  // base 5,000 counted twice
  e.index = 2;
  e.points = 10000;
  CueState st;
  std::vector<SoundCue> c;
  cues_for(e, g, 10.0, st, c);
  ASSERT_EQ(static_cast<int>(c.size()), bonus_ticks(5000, 2));
  EXPECT_EQ(c.size(), 10u) << "5 steps of 1,000, twice";
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(c[i].kind, CueKind::kBonusTick);
    if (i > 0) {
      EXPECT_GT(c[i].time, c[i - 1].time);
    }
  }
  EXPECT_NEAR(c.back().time - c.front().time, 0.81, 0.1);
  EXPECT_EQ(bonus_ticks(0, 3), 0);
  EXPECT_LE(bonus_ticks(1e9, 10), 24);
  EXPECT_LE(bonus_tick_interval(24) * 23, 1.3) << "a long count still takes about a second";
}

TEST(SoundCues, PanFollowsWhereOnTheTable) {
  EXPECT_LT(pan_for(0.0, 0.5), -0.7f);
  EXPECT_FLOAT_EQ(pan_for(0.25, 0.5), 0.0f);
  EXPECT_GT(pan_for(0.5, 0.5), 0.7f);
  EXPECT_LT(pan_for(0.1, 0.5), pan_for(0.2, 0.5));
  EXPECT_FLOAT_EQ(pan_for(std::nan(""), 0.5), 0.0f);
}

// --- the synthesiser and the mixer -------------------------------------------------------

TEST(Synth, EverySoundIsShortFiniteAndStartsFromSilence) {
  for (int k = 0; k < kCueKindCount; ++k) {
    const auto kind = static_cast<CueKind>(k);
    const std::vector<float> s = synthesize(kind, 1);
    ASSERT_FALSE(s.empty()) << to_string(kind);
    EXPECT_LE(s.size(), static_cast<std::size_t>(1.2 * kSampleRate) + 1) << to_string(kind);
    float peak = 0;
    for (float v : s) {
      ASSERT_TRUE(std::isfinite(v)) << to_string(kind);
      peak = std::max(peak, std::abs(v));
    }
    EXPECT_LE(peak, 1.0f) << to_string(kind);
    EXPECT_GT(peak, 0.3f) << to_string(kind);
    EXPECT_LT(std::abs(s.front()), 1e-3f) << to_string(kind) << ": no click at the start";
    EXPECT_LT(std::abs(s.back()), 1e-3f) << to_string(kind) << ": no click at the end";
    // Short: 90% of its energy within the first 0.8 s.
    double e = 0, early = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      e += s[i] * s[i];
      if (i < static_cast<std::size_t>(0.8 * kSampleRate)) early += s[i] * s[i];
    }
    EXPECT_GT(early, 0.9 * e) << to_string(kind);
  }
}

// Magnitudes at 48 log-spaced frequencies (60 Hz .. 12 kHz) over the first 4096 samples.
std::vector<double> spectrum(const std::vector<float>& s) {
  std::vector<double> m;
  const std::size_t n = std::min<std::size_t>(4096, s.size());
  for (int b = 0; b < 48; ++b) {
    const double f = 60 * std::pow(200.0, b / 47.0);
    double re = 0, im = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double w = 0.5 - 0.5 * std::cos(6.283185307179586 * i / n);
      re += w * s[i] * std::cos(6.283185307179586 * f * i / kSampleRate);
      im -= w * s[i] * std::sin(6.283185307179586 * f * i / kSampleRate);
    }
    m.push_back(std::hypot(re, im));
  }
  return m;
}

TEST(Synth, TheSameSeedGivesTheSameSamplesAndEveryKindSoundsDifferent) {
  std::vector<std::vector<double>> spectra;
  for (int k = 0; k < kCueKindCount; ++k) {
    const auto kind = static_cast<CueKind>(k);
    const std::vector<float> a = synthesize(kind, 7), b = synthesize(kind, 7);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << to_string(kind);
    spectra.push_back(spectrum(a));
  }
  // Distinct: no two kinds have nearly the same spectrum over their first 85 ms, or the
  // same length.
  for (int i = 0; i < kCueKindCount; ++i) {
    for (int j = i + 1; j < kCueKindCount; ++j) {
      const auto& a = spectra[static_cast<std::size_t>(i)];
      const auto& b = spectra[static_cast<std::size_t>(j)];
      double ab = 0, aa = 0, bb = 0;
      for (std::size_t f = 0; f < a.size(); ++f) {
        ab += a[f] * b[f];
        aa += a[f] * a[f];
        bb += b[f] * b[f];
      }
      const double similarity = ab / std::sqrt(aa * bb);
      const bool same_length = synthesize(static_cast<CueKind>(i), 1).size() ==
                               synthesize(static_cast<CueKind>(j), 1).size();
      EXPECT_TRUE(similarity < 0.95 || !same_length)
          << to_string(static_cast<CueKind>(i)) << " vs " << to_string(static_cast<CueKind>(j))
          << ": spectral similarity " << similarity;
    }
  }
  // Noise variants differ (no machine-gun repetition of one recording).
  const SoundBank& bank = sound_bank();
  EXPECT_NE(bank.sound(CueKind::kBumper, 0), bank.sound(CueKind::kBumper, 1));
}

TEST(Mixer, ACueStartsAtItsTimeAndNotBefore) {
  for (CueKind kind : {CueKind::kFlipperUp, CueKind::kTarget, CueKind::kRubber, CueKind::kDrain}) {
    const SoundCue c{kind, 0.5f, 0.3f, 0.25};
    const std::vector<std::int16_t> s = render_cues({&c, 1}, kSampleRate / 2, 100);
    const std::int64_t on = first_sound(s, 0);
    EXPECT_GE(on, sample_of(0.25)) << to_string(kind);
    EXPECT_LE(on, sample_of(0.25) + kSampleRate / 1000) << to_string(kind) << ": within 1 ms";
  }
}

TEST(Mixer, LouderCuesAreLouderAndPanIsConstantPower) {
  const SoundCue soft{CueKind::kTarget, impact_level(0.5, 3, 0.15), 0, 0};
  const SoundCue hard{CueKind::kTarget, impact_level(3.0, 3, 0.15), 0, 0};
  const auto a = render_cues({&soft, 1}, kSampleRate / 2, 100);
  const auto b = render_cues({&hard, 1}, kSampleRate / 2, 100);
  EXPECT_GT(rms(b), 1.5 * rms(a));
  EXPECT_NEAR(rms(b) / rms(a), hard.level / soft.level, 0.02 * hard.level / soft.level);
  // Hard left, centre, hard right: the same total power, split differently.
  double power[3], left[3];
  for (int p = 0; p < 3; ++p) {
    const SoundCue c{CueKind::kTarget, 0.5f, static_cast<float>(p - 1), 0};
    const auto s = render_cues({&c, 1}, kSampleRate / 2, 100);
    double l = 0, r = 0;
    for (std::size_t i = 0; i + 1 < s.size(); i += 2) {
      l += static_cast<double>(s[i]) * s[i];
      r += static_cast<double>(s[i + 1]) * s[i + 1];
    }
    power[p] = l + r;
    left[p] = l / (l + r);
  }
  EXPECT_NEAR(power[0] / power[1], 1, 0.01);
  EXPECT_NEAR(power[2] / power[1], 1, 0.01);
  EXPECT_GT(left[0], 0.99);
  EXPECT_NEAR(left[1], 0.5, 0.01);
  EXPECT_LT(left[2], 0.01);
}

TEST(Mixer, ACrowdOfCuesIsLimitedNotClippedAndNeverNaN) {
  Mixer m;
  m.set_gain(1, true);
  for (int i = 0; i < 200; ++i) m.play(SoundCue{CueKind::kBumper, 1, 0, 0}, i % 7);
  m.play(SoundCue{CueKind::kTilt, std::nanf(""), 0, 0}, 0);
  m.play(SoundCue{CueKind::kTilt, 1, std::numeric_limits<float>::infinity(), 0}, 0);
  EXPECT_EQ(m.voices(), 24) << "at most 24 voices";
  std::vector<float> f(2 * 4800);
  m.render(std::span<float>(f));
  float peak = 0;
  for (float v : f) {
    ASSERT_TRUE(std::isfinite(v));
    peak = std::max(peak, std::abs(v));
  }
  EXPECT_LE(peak, kLimiterCeiling + 1e-6f);
  EXPECT_GT(peak, 0.8f * kLimiterCeiling) << "loud, but limited";
  EXPECT_LT(m.take_min_limiter_gain(), 0.3f) << "24 bumpers at once need the limiter";
  std::vector<std::int16_t> s(2 * 4800);
  m.render(std::span<std::int16_t>(s));
  EXPECT_EQ(std::count_if(s.begin(), s.end(), [](std::int16_t v) { return std::abs(v) >= 32767; }),
            0)
      << "no clipped samples";
}

TEST(Mixer, VolumeZeroAndMuteAreExactSilence) {
  std::vector<SoundCue> cues;
  for (int k = 0; k < kCueKindCount; ++k) cues.push_back({static_cast<CueKind>(k), 1, 0, 0.01 * k});
  EXPECT_FALSE(all_zero(render_cues(cues, kSampleRate, 1)));
  EXPECT_TRUE(all_zero(render_cues(cues, kSampleRate, 0)));
  Mixer m;
  m.set_gain(0, true);
  for (const SoundCue& c : cues) m.play(c, 0);
  EXPECT_EQ(m.voices(), 0);
  std::vector<std::int16_t> s(2 * 4800, 1);
  m.render(std::span<std::int16_t>(s));
  EXPECT_TRUE(all_zero(s));
  // Muting while sounds play fades them out within a few milliseconds, then silence.
  Mixer n;
  n.play(SoundCue{CueKind::kTilt, 1, 0, 0}, 0);
  n.render(std::span<std::int16_t>(s));
  EXPECT_FALSE(all_zero(s));
  n.set_gain(0);
  n.render(std::span<std::int16_t>(s));
  EXPECT_TRUE(all_zero(std::span<const std::int16_t>(s).subspan(2 * 960))) << "silent after 20 ms";
  EXPECT_EQ(n.voices(), 0);
}

TEST(Mixer, TheSameCuesGiveTheSameBytes) {
  std::vector<SoundCue> cues;
  for (int i = 0; i < 60; ++i) {
    cues.push_back(
        {static_cast<CueKind>(i % kCueKindCount), 0.3f + 0.01f * i, -1 + i / 30.0f, 0.05 * i});
  }
  EXPECT_EQ(render_cues(cues, 4 * kSampleRate, 70), render_cues(cues, 4 * kSampleRate, 70));
}

// --- a session's sound --------------------------------------------------------------------

TEST(SessionSound, CuesAreStampedWithTheWallTimeOfTheirEvent) {
  SessionOptions o;
  o.tables = {shipped("single")};
  Session s(o);
  s.advance(0.5);
  EXPECT_TRUE(s.take_cues().empty()) << "nothing happens before the launch";
  s.launch_key();
  s.flipper_key(0, true);
  s.advance(0.2);
  s.flipper_key(0, false);
  const std::vector<SoundCue> c = s.take_cues();
  ASSERT_GE(c.size(), 3u);
  EXPECT_EQ(c[0].kind, CueKind::kLaunch);
  EXPECT_NEAR(c[0].time, 0.5, 0.001);
  EXPECT_EQ(c[1].kind, CueKind::kFlipperUp);
  EXPECT_NEAR(c[1].time, 0.5, 0.001);
  EXPECT_LT(c[1].pan, 0);
  EXPECT_EQ(c.back().kind, CueKind::kFlipperDown);
  EXPECT_NEAR(c.back().time, 0.7, 0.001);
  EXPECT_TRUE(s.take_cues().empty()) << "taken once";
  EXPECT_FALSE(s.muted());
  s.toggle_mute();
  EXPECT_TRUE(s.muted());
  EXPECT_NE(s.status().find(" muted=1"), std::string::npos);
}

// The simulation is the same, step for step, whatever the sound does: cues taken or not,
// muted or not, rendered or not.
TEST(SessionSound, SoundNeverChangesTheSimulation) {
  Session quiet(agent_session("flail", 4));
  SessionOptions mo = agent_session("flail", 4);
  mo.muted = true;
  Session muted(mo);
  Session heard(agent_session("flail", 4));
  std::vector<std::string> a, b, c;
  render_session_sound(heard, 900, 100, nullptr, [&](int) { c.push_back(heard.status()); });
  for (int f = 1; f <= 900; ++f) {
    if (f > 1) {
      quiet.advance(kFrame);
      muted.advance(kFrame);
    }
    if (f % 100 == 0) muted.take_cues();
    a.push_back(quiet.status());
    std::string m = muted.status();
    m.replace(m.find(" muted=1"), 8, " muted=0");
    b.push_back(m);
  }
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  EXPECT_NE(a.front(), a.back()) << "the game moved";
}

// The sound of an agent's game on the virtual clock: each cue is made within a frame of its
// event, and heard in the WAV from its time on, not before and not a frame later.
TEST(SessionSound, EachCueIsHeardWithinAFrameOfItsEvent) {
  Session s(agent_session("flail", 3));
  std::vector<SoundCue> cues;
  std::vector<int> frame_of;  // per cue, the frame whose advance made it
  const int frames = 900;
  const std::vector<std::int16_t> wav =
      render_session_sound(s, frames, 100, &cues, [&](int f) { frame_of.resize(cues.size(), f); });
  ASSERT_EQ(wav.size(), static_cast<std::size_t>(frames) * 800 * 2);
  ASSERT_EQ(frame_of.size(), cues.size());
  std::set<CueKind> kinds;
  int isolated = 0;
  for (std::size_t i = 0; i < cues.size(); ++i) {
    const SoundCue& c = cues[i];
    kinds.insert(c.kind);
    // Made by frame f's advance, which ran the simulation from (f - 2) / 60 to (f - 1) / 60 s:
    // the cue's time is its event's, within that frame (an agent's release: 70 ms later).
    const double frame_end = (frame_of[i] - 1) * kFrame;
    const double late = c.kind == CueKind::kFlipperDown ? kAgentReleaseDelay : 0;
    EXPECT_GE(c.time - late, frame_end - kFrame - 1e-9) << i << " " << to_string(c.kind);
    EXPECT_LE(c.time - late, frame_end + 1e-9) << i << " " << to_string(c.kind);
    const std::int64_t at = sample_of(c.time);
    if (at + kSampleRate / 60 >= static_cast<std::int64_t>(wav.size() / 2)) continue;
    // Heard within one frame of its time ...
    const auto span = std::span<const std::int16_t>(wav).subspan(
        static_cast<std::size_t>(2 * at), static_cast<std::size_t>(2 * kSampleRate / 60));
    EXPECT_FALSE(all_zero(span)) << i << " " << to_string(c.kind) << " at " << c.time;
    // ... and where it follows silence, its first sample is at its time (within 1 ms).
    const std::int64_t quiet_from = at - kSampleRate / 200;
    if (quiet_from > 0 && first_sound(wav, quiet_from) >= at) {
      ++isolated;
      EXPECT_LE(first_sound(wav, quiet_from), at + kSampleRate / 1000) << to_string(c.kind);
    }
  }
  EXPECT_TRUE(kinds.count(CueKind::kLaunch));
  EXPECT_TRUE(kinds.count(CueKind::kFlipperUp)) << "the agent flips";
  EXPECT_TRUE(kinds.count(CueKind::kFlipperDown));
  EXPECT_TRUE(kinds.count(CueKind::kDrain));
  EXPECT_GE(isolated, 3) << "cues after silence, to time exactly";
  // Before the first cue (the agent's launch at 0.6 s), silence.
  ASSERT_FALSE(cues.empty());
  EXPECT_GE(first_sound(wav, 0), sample_of(cues.front().time));
  EXPECT_LE(first_sound(wav, 0), sample_of(cues.front().time) + kSampleRate / 1000)
      << "the first sound starts with its cue";
}

TEST(SessionSound, AMutedSessionIsSilentThoughItsEventsHappen) {
  SessionOptions o = agent_session("flail", 3);
  o.muted = true;
  Session s(o);
  std::vector<SoundCue> cues;
  const auto wav = render_session_sound(s, 600, 100, &cues);
  EXPECT_GT(cues.size(), 5u) << "the game made its cues";
  EXPECT_TRUE(all_zero(wav));
  Session loud(agent_session("flail", 3));
  EXPECT_TRUE(all_zero(render_session_sound(loud, 600, 0)));
}

// --- through the real binary --------------------------------------------------------------

TEST(WavOption, WatchWritesTheSameWavEveryTimeAndItIsTheSessionsSound) {
  const std::string a = tmp("a.wav"), b = tmp("b.wav");
  const std::vector<std::string> args = {"watch",  "--agent", "flail",    "--table", "single",
                                         "--seed", "3",       "--frames", "600",     "--wav"};
  for (const std::string& path : {a, b}) {
    std::vector<std::string> v = args;
    v.push_back(path);
    Child c(v, {"DISPLAY", "PINBALL_AUDIO"});  // no display, no sound card needed
    ASSERT_EQ(c.wait_exit(20), 0) << c.stderr_text();
    EXPECT_EQ(c.stderr_text(), "") << "no message about audio: no device is opened";
  }
  const std::string bytes = slurp(a);
  EXPECT_EQ(bytes, slurp(b)) << "same seed, same WAV bytes";
  const Wav w = parse_wav(bytes);
  EXPECT_EQ(w.channels, 2);
  EXPECT_EQ(w.rate, 48000);
  EXPECT_EQ(w.bits, 16);
  ASSERT_EQ(w.samples.size(), 600u * 800 * 2) << "600 frames of 1/60 s";
  EXPECT_FALSE(all_zero(w.samples));
  // Exactly the sound of the same game rendered here, whose timing the tests above check.
  Session s(agent_session("flail", 3));
  EXPECT_TRUE(w.samples == render_session_sound(s, 600, 70, nullptr, {}, kMusicVolume))
      << "default volume 70, music volume 50";
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(WavOption, MuteAndVolumeZeroGiveSilenceAndBadValuesAClearError) {
  // (The music has its own volume: --volume 0 silences the effects, --music-volume 0 it.)
  for (const std::string opt : {"--mute", "--volume=0"}) {
    const std::string p = tmp("quiet.wav");
    Child c({"watch", "--agent", "flail", "--seed", "3", "--frames", "300", "--wav", p, opt,
             "--music-volume=0"},
            {"DISPLAY"});
    ASSERT_EQ(c.wait_exit(20), 0) << c.stderr_text();
    const Wav w = parse_wav(slurp(p));
    ASSERT_EQ(w.samples.size(), 300u * 800 * 2) << opt;
    EXPECT_TRUE(all_zero(w.samples)) << opt;
    std::filesystem::remove(p);
  }
  {
    Child c({"play", "--volume", "101", "--wav", tmp("x.wav")}, {"DISPLAY"});
    EXPECT_EQ(c.wait_exit(8), 2);
    EXPECT_NE(c.stderr_text().find("--volume"), std::string::npos) << c.stderr_text();
  }
  {
    Child c({"play", "--wav", tmp("x.wav"), "--screenshot", tmp("x.png")}, {"DISPLAY"});
    EXPECT_EQ(c.wait_exit(8), 2);
    EXPECT_NE(c.stderr_text().find("--wav and --screenshot"), std::string::npos) << c.stderr_text();
  }
  {
    Child c({"play", "--wav", "/nonexistent/dir/x.wav", "--frames", "10"}, {"DISPLAY"});
    EXPECT_EQ(c.wait_exit(8), 2);
    EXPECT_NE(c.stderr_text().find("/nonexistent/dir/x.wav"), std::string::npos) << c.stderr_text();
  }
}

// The simulation the WAV run plays is the screenshot run's, frame for frame.
TEST(WavOption, TheGameWithSoundIsTheGameWithout) {
  std::vector<std::vector<std::string>> runs;
  for (const std::string out : {"--wav", "--screenshot"}) {
    Child c({"watch", "--agent", "flail", "--seed", "5", "--frames", "400", "--status", "--size",
             "200x400", out, tmp(out == "--wav" ? "s.wav" : "s.png")},
            {"DISPLAY"});
    std::vector<std::string> lines;
    while (auto l = c.line(20)) {
      if (l->rfind("frame ", 0) == 0) lines.push_back(*l);
    }
    ASSERT_EQ(c.wait_exit(20), 0) << c.stderr_text();
    runs.push_back(lines);
  }
  ASSERT_EQ(runs[0].size(), 400u);
  EXPECT_EQ(runs[0], runs[1]);
  std::filesystem::remove(tmp("s.wav"));
  std::filesystem::remove(tmp("s.png"));
}

// --- the live output ------------------------------------------------------------------------

// ALSA's null device (it has no clock: the mixer thread paces itself and emulates the DAC's
// delay): every cue pushed is played, and reaches the emulated DAC well within 30 ms.
TEST(SoundOutput, OnAlsasNullDeviceEveryCueIsPlayedWithin30ms) {
  SoundSettings st;
  st.device = "null";
  std::vector<std::string> said;
  SoundOutput out(st, [&](const std::string& l) { said.push_back(l); });
  for (int i = 0; i < 300 && !out.playing(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(out.playing()) << (said.empty() ? "" : said[0]);
  int pushed = 0;
  for (int i = 0; i < 40; ++i) {
    const SoundCue c{static_cast<CueKind>(i % kCueKindCount), 0.5f, 0, 0};
    out.push({&c, 1}, 0, SoundOutput::Clock::now());
    ++pushed;
    std::this_thread::sleep_for(std::chrono::milliseconds(7));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const SoundReport r = out.report();
  EXPECT_TRUE(said.empty()) << said[0];
  EXPECT_EQ(r.cues, pushed);
  EXPECT_EQ(r.dropped, 0);
  EXPECT_FALSE(r.paced) << r.device;
  EXPECT_EQ(r.period, 240);
  ASSERT_EQ(static_cast<int>(r.latency_ms.size()), pushed);
  std::vector<double> l = r.latency_ms;
  std::sort(l.begin(), l.end());
  EXPECT_GT(l.front(), 0);
  EXPECT_LT(l[l.size() / 2], 30) << out.report_line();
  EXPECT_NE(out.report_line().find("median"), std::string::npos);
}

TEST(SoundOutput, AMissingDeviceSaysSoOnceAndTheRestIsSilentAndQuick) {
  for (const std::string device : {"pinball_no_such_device", ""}) {
    SoundSettings st;
    st.device = device;
    st.off_reason = "PINBALL_AUDIO=none";
    std::vector<std::string> said;
    const auto t0 = std::chrono::steady_clock::now();
    {
      SoundOutput out(st, [&](const std::string& l) { said.push_back(l); });
      const SoundCue c{CueKind::kBumper, 1, 0, 0};
      for (int i = 0; i < 5000; ++i) out.push({&c, 1}, 0, SoundOutput::Clock::now());
      out.set_muted(true);
      EXPECT_FALSE(out.playing());
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
    ASSERT_EQ(said.size(), 1u) << device;
    EXPECT_EQ(said[0].rfind("pinball: sound: no audio device (", 0), 0u) << said[0];
    EXPECT_NE(said[0].find("); playing silent"), std::string::npos) << said[0];
    EXPECT_NE(said[0].find(device.empty() ? "PINBALL_AUDIO=none" : device), std::string::npos)
        << said[0];
  }
}

// --- music (issue 29) ----------------------------------------------------------------------

// The theme for the game's state: attract, play, and multiball's over a mode's over play's.
TEST(Music, TheSelectorGivesATemeForEachStateAndMode) {
  EXPECT_EQ(music_theme(MusicState::kSilent, 3, true), kNoTheme);
  EXPECT_EQ(music_theme(MusicState::kAttract, -1, false), kThemeAttract);
  EXPECT_EQ(music_theme(MusicState::kPlay, -1, false), kThemePlay);
  EXPECT_EQ(music_theme(MusicState::kPlay, 0, false), kThemeMode0);
  EXPECT_EQ(music_theme(MusicState::kPlay, 2, false), kThemeMode0 + 2);
  EXPECT_EQ(music_theme(MusicState::kPlay, 2, true), kThemeMultiball);
  EXPECT_EQ(music_theme(MusicState::kPlay, -1, true), kThemeMultiball);
}

// Four seconds of one theme, alone.
std::vector<float> theme_samples(int theme) {
  Music m;
  m.set_theme(theme);
  std::vector<float> out(static_cast<std::size_t>(4 * kSampleRate) * 2, 0.0f);
  m.render_add(std::span<float>(out), 1.0f);
  return out;
}

// Each theme is its own music: its samples, and the notes it plays (the spectrum's peaks),
// differ from every other's; each is deterministic, and none is silent or too loud.
TEST(Music, EveryThemeSoundsAndDiffersFromTheOthers) {
  std::vector<int> themes = {kThemeAttract, kThemePlay, kThemeMultiball};
  for (int m = 0; m < kModeThemes; ++m) themes.push_back(kThemeMode0 + m);
  std::vector<std::vector<float>> heard;
  for (const int t : themes) {
    heard.push_back(theme_samples(t));
    EXPECT_EQ(heard.back(), theme_samples(t)) << "theme " << t << " twice, the same samples";
    double e = 0, peak = 0;
    for (float v : heard.back()) e += v * v, peak = std::max(peak, std::abs(double{v}));
    const double rms = std::sqrt(e / static_cast<double>(heard.back().size()));
    EXPECT_GT(rms, 0.02) << "theme " << t << " sounds";
    EXPECT_LT(peak, 2.0) << "theme " << t;
  }
  for (std::size_t a = 0; a < heard.size(); ++a) {
    for (std::size_t b = a + 1; b < heard.size(); ++b) {
      double diff = 0, e = 0;
      for (std::size_t i = 0; i < heard[a].size(); ++i) {
        diff += (heard[a][i] - heard[b][i]) * (heard[a][i] - heard[b][i]);
        e += heard[a][i] * heard[a][i];
      }
      EXPECT_GT(diff, 0.5 * e) << "themes " << themes[a] << " and " << themes[b];
    }
  }
  Music none;
  none.set_theme(kNoTheme);
  std::vector<float> quiet(9600, 0.0f);
  none.render_add(std::span<float>(quiet), 1.0f);
  EXPECT_TRUE(std::all_of(quiet.begin(), quiet.end(), [](float v) { return v == 0; }));
}

// A person's game waiting at the plunger makes no sound cue: what is heard is the music, at
// the music volume; none at 0 or muted (M mutes everything); and the effects' volume does not
// silence it.
TEST(Music, ASessionsMusicFollowsTheMusicVolumeAndMute) {
  SessionOptions o;
  o.tables = {shipped("arcade")};
  const auto heard = [&](int volume, int music, bool mute) {
    Session s(o);
    if (mute) s.toggle_mute();
    return render_session_sound(s, 120, volume, nullptr, {}, music);
  };
  {
    Session s(o);
    EXPECT_EQ(s.music_theme(), kThemePlay);
  }
  const std::vector<std::int16_t> music = heard(70, 50, false);
  EXPECT_FALSE(all_zero(music));
  EXPECT_GT(rms(music), 200.0);
  EXPECT_TRUE(all_zero(heard(70, 0, false))) << "music volume 0";
  EXPECT_TRUE(all_zero(heard(70, 50, true))) << "muted";
  EXPECT_EQ(heard(0, 50, false), music) << "the effects' volume is not the music's";
  EXPECT_GT(rms(heard(70, 100, false)), 1.5 * rms(music)) << "louder at 100";
}

// A different theme changes what a session's sound renders: the attract theme against the
// play theme, through the same mixer (a session paused is silent: no theme).
TEST(Music, ADifferentThemeChangesTheRenderedSound) {
  const auto render = [](int theme, int frames) {
    Mixer mix;
    mix.set_music(theme);
    mix.set_music_gain(volume_gain(50) * kMusicLevel, true);
    std::vector<std::int16_t> out(static_cast<std::size_t>(frames) * 800 * 2);
    mix.render(std::span<std::int16_t>(out));
    return out;
  };
  const auto play = render(kThemePlay, 240), attract = render(kThemeAttract, 240);
  EXPECT_NE(play, attract);
  EXPECT_FALSE(all_zero(play));
  EXPECT_FALSE(all_zero(attract));
  EXPECT_TRUE(all_zero(render(kNoTheme, 60)));
  SessionOptions o;
  o.tables = {shipped("arcade")};
  Session paused(o);
  paused.toggle_pause();
  EXPECT_EQ(paused.music_theme(), kNoTheme);
  EXPECT_TRUE(all_zero(render_session_sound(paused, 60, 70, nullptr, {}, 50)));
}

// The binary's --music-volume: the music is in --wav at the default volume, and 0 removes it.
TEST(WavOption, TheMusicVolumeOptionSetsTheMusic) {
  for (const std::string vol : {"", "0"}) {
    const std::string p = tmp("music.wav");
    std::vector<std::string> args = {"play", "--seed", "3", "--frames", "120", "--wav", p};
    if (!vol.empty()) args.push_back("--music-volume=" + vol);
    Child c(args, {"DISPLAY"});
    ASSERT_EQ(c.wait_exit(20), 0) << c.stderr_text();
    const Wav w = parse_wav(slurp(p));
    ASSERT_EQ(w.samples.size(), 120u * 800 * 2);
    EXPECT_EQ(all_zero(w.samples), vol == "0") << "--music-volume '" << vol << "'";
    std::filesystem::remove(p);
  }
  Child bad({"play", "--music-volume", "101", "--wav", tmp("x.wav")}, {"DISPLAY"});
  EXPECT_EQ(bad.wait_exit(10), 2);
}

}  // namespace
}  // namespace pinball::view
