// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Game events to sound cues: the one mapping (see sound_cues.hpp). Every EventKind is mapped
// here, also those the shipped tables do not emit yet, so they sound the day they fire.
#include "pinball/view/sound_cues.hpp"

#include <algorithm>
#include <cmath>

namespace pinball::view {

const char* to_string(CueKind k) {
  static const char* const kNames[kCueKindCount] = {
      "flipper-up",  "flipper-down", "flipper-strike", "bumper",     "slingshot",  "target",
      "drop-target", "bank-reset",   "rollover",       "rubber",     "launch",     "drain",
      "bonus",       "bonus-tick",   "extra-ball",     "skill-shot", "ball-saved", "multiplier",
      "nudge",       "tilt-warning", "tilt",           "game-over"};
  const int i = static_cast<int>(k);
  return i >= 0 && i < kCueKindCount ? kNames[i] : "?";
}

float impact_level(double speed, double full_speed, double floor) {
  if (!(speed > 0) || !(full_speed > 0)) return static_cast<float>(floor);
  const double u = std::min(1.0, speed / full_speed);
  // A power below 1: loudness grows fast for gentle hits and saturates for hard ones.
  return static_cast<float>(floor + (1 - floor) * std::pow(u, 0.7));
}

float pan_for(double x, double width) {
  if (!(width > 0) || !std::isfinite(x)) return 0;
  return static_cast<float>(0.8 * std::clamp(2 * x / width - 1, -1.0, 1.0));
}

CueKind contact_cue_kind(const Body& body, bool scored) {
  switch (body.kind) {
    case Body::Kind::kObstacle:
      if (body.kick > 0) return CueKind::kBumper;
      return scored ? CueKind::kTarget : CueKind::kRubber;
    case Body::Kind::kWall:
    case Body::Kind::kArc:
      if (body.kick > 0) return CueKind::kSlingshot;
      return scored ? CueKind::kTarget : CueKind::kRubber;
    case Body::Kind::kFlipper:
      return CueKind::kFlipperStrike;
    case Body::Kind::kDropTarget:
      return scored ? CueKind::kDropTarget : CueKind::kRubber;
  }
  return CueKind::kRubber;
}

int bonus_ticks(double base, int multiplier) {
  if (!(base > 0)) return 0;
  // Count the base in round steps: the largest power of ten that still gives three or more.
  double step = 1;
  while (base / (step * 10) >= 3) step *= 10;
  const int per_pass = std::clamp(static_cast<int>(std::ceil(base / step - 1e-9)), 1, 12);
  return std::clamp(per_pass * std::max(1, multiplier), 1, 24);
}

double bonus_tick_interval(int ticks) {
  return ticks <= 0 ? 0.0 : std::clamp(1.0 / ticks, 0.042, 0.09);
}

namespace {

// Speeds (m/s) at which each impact sound reaches full loudness.
constexpr double kFullBumper = 3.0, kFullTarget = 3.0, kFullRubber = 4.0, kFullStrike = 4.0;

void contact_cue(const Event& e, const Game& g, double time, CueState& st,
                 std::vector<SoundCue>& out) {
  const auto& bodies = g.world().bodies();
  if (e.body < 0 || static_cast<std::size_t>(e.body) >= bodies.size()) return;
  const Body& b = bodies[static_cast<std::size_t>(e.body)];
  const CueKind kind = contact_cue_kind(b, e.kind == EventKind::kHit);
  const float pan = pan_for(e.at.x(), g.table().width);
  float level = 0;
  switch (kind) {
    case CueKind::kBumper:
    case CueKind::kSlingshot:
      // The coil fires at full force; the ball's speed adds to the bang.
      level = impact_level(e.speed, kFullBumper, 0.45);
      break;
    case CueKind::kTarget:
      level = impact_level(e.speed, kFullTarget, 0.15);
      break;
    case CueKind::kFlipperStrike:
      if (e.speed < kRubberMinSpeed) return;
      level = 0.6f * impact_level(e.speed, kFullStrike, 0.1);
      break;
    default:  // rubber: quiet, and only for real bounces, at most one per kRubberMinGap
      if (e.speed < kRubberMinSpeed ||
          (st.last_rubber >= 0 && time - st.last_rubber < kRubberMinGap))
        return;
      st.last_rubber = time;
      level = 0.45f * impact_level(e.speed, kFullRubber, 0.1);
      break;
  }
  out.push_back(SoundCue{kind, level, pan, time});
}

// The events heard as one cue at a fixed level: centred, or from where they happened.
struct FixedCue {
  EventKind event;
  CueKind cue;
  float level;
  bool centred;
};
constexpr FixedCue kFixedCues[] = {
    {EventKind::kBankReset, CueKind::kBankReset, 0.7f, true},
    {EventKind::kRollover, CueKind::kRollover, 0.6f, false},
    {EventKind::kBallEnd, CueKind::kDrain, 0.8f, false},
    {EventKind::kGameOver, CueKind::kGameOver, 0.7f, true},
    {EventKind::kBonus, CueKind::kBonus, 0.8f, true},
    {EventKind::kExtraBall, CueKind::kExtraBall, 0.9f, true},
    {EventKind::kSkillShot, CueKind::kSkillShot, 0.85f, true},
    {EventKind::kBallSaved, CueKind::kBallSaved, 0.8f, true},
    {EventKind::kMultiplier, CueKind::kMultiplier, 0.75f, true},
    {EventKind::kTiltWarning, CueKind::kTiltWarning, 0.75f, true},
    {EventKind::kTilt, CueKind::kTilt, 0.9f, true},
    // Progress through a game, heard with the cues of their kin.
    {EventKind::kModeStarted, CueKind::kBonus, 0.8f, true},
    {EventKind::kModeCompleted, CueKind::kExtraBall, 0.9f, true},
    {EventKind::kLockLit, CueKind::kMultiplier, 0.7f, true},
    {EventKind::kLock, CueKind::kBankReset, 0.85f, true},
    {EventKind::kMultiball, CueKind::kExtraBall, 1.0f, true},
    {EventKind::kJackpot, CueKind::kSkillShot, 1.0f, true},
    {EventKind::kExtraBallLit, CueKind::kMultiplier, 0.75f, true},
    {EventKind::kReplay, CueKind::kExtraBall, 1.0f, true},
    {EventKind::kKickbackLit, CueKind::kMultiplier, 0.6f, true},
    {EventKind::kKickback, CueKind::kLaunch, 0.9f, false},
    {EventKind::kSpinner, CueKind::kRollover, 0.5f, false},
    {EventKind::kBallAdded, CueKind::kLaunch, 0.8f, false},
    // A made ramp or orbit, heard from where the ball came out of it.
    {EventKind::kRampMade, CueKind::kSkillShot, 0.9f, false},
    {EventKind::kOrbitMade, CueKind::kBonus, 0.85f, false},
};

void end_bonus_cues(const Event& e, double time, std::vector<SoundCue>& out) {
  const double base = e.value > 0 ? e.value : static_cast<double>(e.points);
  const int n = bonus_ticks(base, e.index);
  const double gap = bonus_tick_interval(n);
  for (int i = 0; i < n; ++i) {
    // The count runs a little louder towards its end, and the last tick is the loudest.
    const float level = i + 1 == n ? 0.9f : 0.55f + 0.2f * static_cast<float>(i) / n;
    out.push_back(SoundCue{CueKind::kBonusTick, level, 0, time + gap * i});
  }
}

}  // namespace

void cues_for(const Event& e, const Game& g, double time, CueState& st,
              std::vector<SoundCue>& out) {
  const double width = g.table().width;
  const auto at = [&](CueKind k, float level) {
    out.push_back(SoundCue{k, level, pan_for(e.at.x(), width), time});
  };
  const auto centre = [&](CueKind k, float level) { out.push_back(SoundCue{k, level, 0, time}); };
  switch (e.kind) {
    case EventKind::kFlipper: {
      const int side = e.index == 1 ? 1 : 0;
      if (e.on) {
        st.press_time[side] = time;
        at(CueKind::kFlipperUp, 0.85f);
      } else {
        // An agent presses and releases in one tick: let the release follow the press.
        const double t = st.press_time[side] == time ? time + kAgentReleaseDelay : time;
        out.push_back(SoundCue{CueKind::kFlipperDown, 0.6f, pan_for(e.at.x(), width), t});
      }
      break;
    }
    case EventKind::kHit:
    case EventKind::kContact:
    case EventKind::kFlipperStrike:
      contact_cue(e, g, time, st, out);
      break;
    case EventKind::kDropTarget:
      at(CueKind::kDropTarget, impact_level(e.speed, kFullTarget, 0.35));
      break;
    case EventKind::kBankReset:
    case EventKind::kRollover:
    case EventKind::kBallEnd:
    case EventKind::kGameOver:
    case EventKind::kBonus:
    case EventKind::kExtraBall:
    case EventKind::kSkillShot:
    case EventKind::kBallSaved:
    case EventKind::kMultiplier:
    case EventKind::kTiltWarning:
    case EventKind::kTilt:
    case EventKind::kModeStarted:
    case EventKind::kModeCompleted:
    case EventKind::kLockLit:
    case EventKind::kLock:
    case EventKind::kMultiball:
    case EventKind::kJackpot:
    case EventKind::kExtraBallLit:
    case EventKind::kReplay:
    case EventKind::kKickbackLit:
    case EventKind::kKickback:
    case EventKind::kSpinner:
    case EventKind::kBallAdded:
    case EventKind::kRampMade:
    case EventKind::kOrbitMade:
      for (const FixedCue& f : kFixedCues) {
        if (f.event != e.kind) continue;
        if (f.centred) {
          centre(f.cue, f.level);
        } else {
          at(f.cue, f.level);
        }
      }
      break;
    case EventKind::kLaunch:
      at(CueKind::kLaunch, static_cast<float>(0.35 + 0.65 * std::clamp(e.value, 0.0, 1.0)));
      break;
    case EventKind::kEndBonus:
      end_bonus_cues(e, time, out);
      break;
    case EventKind::kNudge:
      // The thud comes from the side the table was pushed towards (0 left, 1 right, 2 up).
      out.push_back(SoundCue{CueKind::kNudge, 0.8f,
                             e.index == 0 ? -0.4f : (e.index == 1 ? 0.4f : 0.0f), time});
      break;
    case EventKind::kMatch:  // a won match knocks (a free game), a lost one is silent
      if (e.on) centre(CueKind::kExtraBall, 1.0f);
      break;
    case EventKind::kModeEnded:  // a mode that ran out says nothing (the music changes)
    case EventKind::kMultiballEnd:
    case EventKind::kRearm:  // the ball rolled back onto the plunger: the thud of its landing
    case EventKind::kLamp:   // lamps are seen, not heard
      break;
  }
}

}  // namespace pinball::view
