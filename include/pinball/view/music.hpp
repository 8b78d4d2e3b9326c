// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The music (issue 29): a synthesised theme per game state, made here from sines and
// envelopes (no samples, no library), as the sound effects are. A theme is a tempo, a key and
// scale, a four-chord progression, a bass line, an arpeggiated lead and a pad; the attract
// mode, normal play, multiball and each mode have their own. The selector takes the game's
// mode and multiball as plain inputs (Session wires them). Deterministic: the same theme
// changes at the same samples give the same samples.
#include <cstdint>
#include <span>
#include <vector>

namespace pinball::view {

// What the game is doing, as far as the music cares.
enum class MusicState : std::uint8_t {
  kSilent,   // no theme: game over, a replay, paused
  kAttract,  // the attract mode
  kPlay,     // a game being played (a ball in play or waiting at the plunger)
};

inline constexpr int kNoTheme = -1;
inline constexpr int kThemeAttract = 0, kThemePlay = 1, kThemeMultiball = 2, kThemeMode0 = 3;
inline constexpr int kModeThemes = 8;  // mode themes, kThemeMode0 + (mode % kModeThemes)

// The theme for `state`: in play, multiball's theme over a mode's over the play theme; `mode`
// is the game's mode index running now (-1: none).
int music_theme(MusicState state, int mode, bool multiball);

// The music's level at full music volume: under the effects' (a voice at full level peaks at
// 0.7), so the game's sounds stay on top.
inline constexpr float kMusicLevel = 0.5f;

class Music {
 public:
  // A new theme (kNoTheme: silence) starts at its first bar; the notes of the old one ring out.
  void set_theme(int theme);
  int theme() const { return theme_; }
  // Adds the next out.size() / 2 interleaved stereo frames (48 kHz) of the theme, times `gain`,
  // into `out`.
  void render_add(std::span<float> out, float gain);
  // Notes sounding (a theme playing, or the last one's ringing out).
  bool sounding() const { return theme_ != kNoTheme || !notes_.empty(); }

 private:
  struct Note {
    double phase = 0, step = 0;  // radians, radians per sample
    double amp = 0, decay = 1;   // level, per-sample decay factor
    std::int64_t age = 0, length = 0;
    float left = 0, right = 0;
    int timbre = 0;  // 0 sine+3rd (bass), 1 odd harmonics (lead), 2 soft sine (pad)
  };
  void start_step();
  void add_note(int midi, double amp, double seconds, int timbre, float pan);

  int theme_ = kNoTheme;
  std::int64_t until_step_ = 0;  // samples to the next sixteenth
  std::int64_t step_ = 0;        // sixteenths since the theme began
  std::vector<Note> notes_;
};

}  // namespace pinball::view
