// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The synthesiser and the mixer, with no audio library: every cue kind's sound is made here
// from sines, seeded noise, band-pass filters and envelopes (no recorded or downloaded
// samples), and the mixer sums voices into 48 kHz stereo with constant-power pan, a peak
// limiter and a master gain. The live output and the WAV renderer both play cues through
// this one mixer. Deterministic: the same cues give the same samples, bit for bit.
#include <cstdint>
#include <span>
#include <vector>

#include "pinball/view/music.hpp"
#include "pinball/view/sound_cues.hpp"

namespace pinball::view {

inline constexpr int kSampleRate = 48000;  // frames per second, everywhere
inline constexpr int kSoundVariants = 4;   // noise variants of each kind, played in turn
// The limiter keeps every output sample within this (about -1 dBFS).
inline constexpr float kLimiterCeiling = 0.89f;

// The sound of `kind` at full level: mono samples at kSampleRate, peak exactly the kind's
// loudness (<= 1), at most 1.2 s long. The same (kind, seed) gives the same samples.
std::vector<float> synthesize(CueKind kind, std::uint64_t seed);

// Every kind's sound in kSoundVariants variants, synthesised once (a tenth of a second of
// CPU), shared by all mixers.
class SoundBank {
 public:
  SoundBank();
  // The samples of `kind`, variant `variant` (taken modulo kSoundVariants).
  const std::vector<float>& sound(CueKind kind, int variant) const;

 private:
  std::vector<std::vector<float>> sounds_;  // kind * kSoundVariants + variant
};

// The process's one bank, built on first use (thread-safe).
const SoundBank& sound_bank();

// The master gain for a volume setting 0..100: (volume / 100)^2, so equal steps sound
// roughly equal; 0 is exact silence.
float volume_gain(int volume);

class Mixer {
 public:
  // `max_voices`: sounds playing at once; a new cue beyond that replaces the oldest voice.
  explicit Mixer(const SoundBank& bank = sound_bank(), int max_voices = 24);

  // Starts `cue` `delay` frames after the first frame the next render() produces. Ignored
  // while the master gain is (going to) 0, so a muted mixer stays silent. A level or pan
  // that is not finite counts as 0.
  void play(const SoundCue& cue, std::int64_t delay);
  // Mixes the next out.size() / 2 stereo frames (interleaved left, right) into `out`
  // (overwritten): voices, limiter (every |sample| <= kLimiterCeiling), then master gain.
  void render(std::span<float> out);
  // The same, converted to signed 16-bit (rounded to nearest).
  void render(std::span<std::int16_t> out);
  // The master gain 0..1 (volume and mute), reached within about 5 ms without a click;
  // `at_once` jumps there (start-up). At 0, voices are dropped and the output is all zero.
  void set_gain(float gain, bool at_once = false);
  float gain() const { return target_; }  // the master gain being reached
  // The music (music.hpp): its theme, and its own gain 0..1 (the music volume; 0 when muted),
  // reached within about 5 ms as the master gain is. The music is added after the effects'
  // master gain, so each volume sets its own; a second peak limiter keeps the sum under
  // kLimiterCeiling. With the music's gain at 0 the output is the effects' alone, bit for bit.
  void set_music(int theme) { music_.set_theme(theme); }
  void set_music_gain(float gain, bool at_once = false);
  bool music_sounding() const { return music_gain_ > 0 && music_.sounding(); }
  // Stops every voice at once.
  void clear() { voices_.clear(); }
  int voices() const { return static_cast<int>(voices_.size()); }  // playing or due
  // The limiter's smallest gain since the last call (1: it did not act).
  float take_min_limiter_gain();

 private:
  struct Voice {
    const std::vector<float>* samples = nullptr;
    std::size_t pos = 0;
    std::int64_t delay = 0;
    float left = 0, right = 0;  // gains
    std::uint64_t serial = 0;
  };
  const SoundBank& bank_;
  std::size_t max_voices_;
  std::vector<Voice> voices_;
  std::vector<float> mix_;
  std::uint64_t serial_ = 0;
  int variant_[kCueKindCount] = {};
  float limiter_ = 1, min_limiter_ = 1;
  float gain_ = 1, target_ = 1;
  Music music_;
  std::vector<float> music_mix_;
  float music_gain_ = 0, music_target_ = 0, music_limiter_ = 1;
  void render_effects(std::span<float> out);
  void add_music(std::span<float> out);
};

}  // namespace pinball::view
