// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Sound cues: what the game should sound like, as plain data, with no audio library. The
// session turns every game event into cues (cues_for, the one place that maps events to
// sounds); the synthesiser and mixer (sound_synth.hpp) turn cues into samples; the live
// output (sound_output.hpp) and the WAV renderer play them. Cues only listen: nothing here
// can change the simulation.
#include <cstdint>
#include <vector>

#include "pinball/game/game.hpp"

namespace pinball::view {

// One kind of sound effect. Each has its own synthesised voice (docs/frontend.md, "Sound").
enum class CueKind : std::uint8_t {
  kFlipperUp,      // flipper button pressed: the solenoid's clunk
  kFlipperDown,    // flipper button released: the softer knock of the rest stop
  kFlipperStrike,  // the ball struck by a flipper: a rubber thock
  kBumper,         // pop bumper (an obstacle with a kick): a bang with a metallic ring
  kSlingshot,      // slingshot (a wall with a kick): a sharp crack
  kTarget,         // a passive scoring target: a bell ding
  kDropTarget,     // a drop target going down: a click and a thud
  kBankReset,      // a bank of drop targets standing up: three quick clacks
  kRollover,       // a rollover sensor: a light tick-chime
  kRubber,         // a soft contact that scores nothing (walls, posts, guards): a quiet tick
  kLaunch,         // the plunger: a thump with a spring's ring and a whoosh
  kDrain,          // the ball ended: a falling "womp"
  kBonus,          // a bonus group completed: a rising four-note arpeggio
  kBonusTick,      // one step of the end-of-ball bonus count: a short chime-click
  kExtraBall,      // an extra ball: a five-note fanfare
  kSkillShot,      // the skill shot: a rising sweep and a ding
  kBallSaved,      // the ball saver: two rising notes
  kMultiplier,     // the bonus multiplier went up: two quick notes
  kNudge,          // the table nudged: a cabinet thud with a rattle
  kTiltWarning,    // a tilt warning: a short buzz
  kTilt,           // tilt: a long, rough buzz
  kGameOver,       // the last ball ended: three falling notes
};
inline constexpr int kCueKindCount = static_cast<int>(CueKind::kGameOver) + 1;
// "flipper-up", "bumper", ...
const char* to_string(CueKind k);

// One sound to play.
struct SoundCue {
  CueKind kind = CueKind::kRubber;
  float level = 1;  // loudness 0..1 (follows the impact speed where there is one)
  float pan = 0;    // -1 (left) .. 1 (right), from where on the table it happened
  double time = 0;  // session wall time (s) at which it should start sounding
};

// What cues_for remembers between events (rate limits, agents' flips).
struct CueState {
  double press_time[2] = {-1, -1};  // wall time of each flipper's latest press
  double last_rubber = -1;          // wall time of the latest soft-contact tick
};

// Seconds an agent's release (in the same tick as its press) is delayed, so that its flip
// is heard as a press and a release, as a person's is.
inline constexpr double kAgentReleaseDelay = 0.07;
// Soft contacts slower than this (m/s) make no sound; faster ones at most one per this long.
inline constexpr double kRubberMinSpeed = 0.3;
inline constexpr double kRubberMinGap = 0.03;

// Appends to `out` the cues for event `e` of `game`, which happened at session wall time
// `time` (zero, one or, for the end-of-ball bonus count, several cues; later ones may lie in
// the future). The one place that maps game events to sounds.
void cues_for(const Event& e, const Game& game, double time, CueState& state,
              std::vector<SoundCue>& out);

// The cue kind of a contact with `body`: bumper, slingshot, target or rubber. `scored`: the
// contact was a scoring hit (EventKind::kHit).
CueKind contact_cue_kind(const Body& body, bool scored);

// Loudness 0..1 of an impact at `speed` m/s: grows strictly with speed up to `full_speed`
// (then 1), never below `floor` (a slow hit is still heard).
float impact_level(double speed, double full_speed, double floor = 0.1);

// Pan -1..1 for a point at `x` metres on a table `width` metres wide (a little narrower than
// hard left and right: the table is in front of the player).
float pan_for(double x, double width);

// The end-of-ball bonus count: the number of ticks for a bonus of `base` points counted
// `multiplier` times (one tick per counted step, 1..24), and the seconds between ticks.
int bonus_ticks(double base, int multiplier);
double bonus_tick_interval(int ticks);

}  // namespace pinball::view
