// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/view/music.hpp"

#include <algorithm>
#include <cmath>

#include "pinball/view/sound_synth.hpp"

namespace pinball::view {

namespace {

constexpr double kTwoPi = 6.283185307179586;

// A theme's recipe.
struct Theme {
  double bpm;
  int root;                // MIDI note of the key's tonic (the bass an octave below)
  const int* scale;        // seven semitone offsets
  int chords[4];           // scale degrees of the four bars' chords
  const int* arp;          // the lead's sixteen steps: chord tones 0..3, -1 rest
  const int* bass;         // the bass's sixteen steps: 0 root, 1 fifth, 2 octave, -1 rest
  double lead, pad, kick;  // levels
};

constexpr int kMajor[7] = {0, 2, 4, 5, 7, 9, 11};
constexpr int kMinor[7] = {0, 2, 3, 5, 7, 8, 10};
constexpr int kDorian[7] = {0, 2, 3, 5, 7, 9, 10};
constexpr int kArpUp[16] = {0, 1, 2, 3, 2, 1, 0, 1, 2, 3, 2, 1, 0, -1, 2, -1};
constexpr int kArpDrive[16] = {0, 0, 2, 0, 3, 0, 2, 1, 0, 0, 2, 0, 3, 2, 1, 2};
constexpr int kArpSparse[16] = {0, -1, -1, 2, -1, -1, 1, -1, 3, -1, -1, 2, -1, 1, -1, -1};
constexpr int kArpWide[16] = {0, 2, 3, 1, 2, 3, 0, 3, 1, 2, 0, 3, 2, 1, 3, 2};
constexpr int kBassWalk[16] = {0, -1, -1, 0, -1, -1, 1, -1, 0, -1, -1, 0, 2, -1, 1, -1};
constexpr int kBassEight[16] = {0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 1, -1, 2, -1};
constexpr int kBassHalf[16] = {0, -1, -1, -1, -1, -1, -1, -1, 1, -1, -1, -1, -1, -1, -1, -1};

Theme theme_of(int theme) {
  switch (theme) {
    case kThemeAttract:  // unhurried, major, wide arpeggios: come and play
      return Theme{104, 60, kMajor, {0, 5, 3, 4}, kArpWide, kBassHalf, 0.55, 0.5, 0};
    case kThemePlay:  // a minor groove
      return Theme{124, 57, kMinor, {0, 5, 2, 6}, kArpUp, kBassWalk, 0.5, 0.35, 0.5};
    case kThemeMultiball:  // fast and driving
      return Theme{152, 62, kMinor, {0, 6, 5, 4}, kArpDrive, kBassEight, 0.6, 0.3, 0.8};
    default: {
      // Mode m: its own key (a fourth apart each), tempo, scale and figure.
      const int m = std::max(0, theme - kThemeMode0) % kModeThemes;
      static constexpr const int* kArps[3] = {kArpSparse, kArpUp, kArpDrive};
      static constexpr const int* kBasses[3] = {kBassEight, kBassWalk, kBassEight};
      return Theme{132.0 + 6 * (m % 4),
                   55 + (m * 5) % 12,
                   m % 2 == 0 ? kDorian : kMinor,
                   {0, m % 3 == 0 ? 3 : 5, 4, m % 2 == 0 ? 6 : 2},
                   kArps[m % 3],
                   kBasses[m % 3],
                   0.55,
                   0.3,
                   0.6};
    }
  }
}

// The MIDI note of scale degree `d` (any integer: octaves wrap) above `root`.
int degree_note(const Theme& t, int d) {
  const int octave = d >= 0 ? d / 7 : -((-d + 6) / 7);
  return t.root + 12 * octave + t.scale[((d % 7) + 7) % 7];
}

double midi_hz(int n) {
  return 440.0 * std::pow(2.0, (n - 69) / 12.0);
}

}  // namespace

int music_theme(MusicState state, int mode, bool multiball) {
  switch (state) {
    case MusicState::kSilent:
      return kNoTheme;
    case MusicState::kAttract:
      return kThemeAttract;
    case MusicState::kPlay:
      break;
  }
  if (multiball) return kThemeMultiball;
  if (mode >= 0) return kThemeMode0 + mode % kModeThemes;
  return kThemePlay;
}

void Music::set_theme(int theme) {
  if (theme == theme_) return;
  theme_ = theme;
  step_ = 0;
  until_step_ = 0;
}

void Music::add_note(int midi, double amp, double seconds, int timbre, float pan) {
  Note n;
  n.step = kTwoPi * midi_hz(midi) / kSampleRate;
  n.amp = amp;
  n.length = static_cast<std::int64_t>(seconds * kSampleRate);
  // Down to about -40 dB over the note's length.
  n.decay = std::exp(std::log(0.01) / std::max<double>(1.0, static_cast<double>(n.length)));
  n.timbre = timbre;
  const double angle = (pan + 1) * kTwoPi / 8;
  n.left = static_cast<float>(std::cos(angle));
  n.right = static_cast<float>(std::sin(angle));
  if (notes_.size() >= 24) notes_.erase(notes_.begin());
  notes_.push_back(n);
}

void Music::start_step() {
  const Theme t = theme_of(theme_);
  const double sixteenth = 60.0 / t.bpm / 4;
  const int pos = static_cast<int>(step_ % 16);
  const int bar = static_cast<int>((step_ / 16) % 4);
  const int chord = t.chords[bar];
  // The chord's tones: the degree, a third and a fifth above, and the octave.
  const int tones[4] = {chord, chord + 2, chord + 4, chord + 7};
  if (t.bass[pos] >= 0) {
    const int d = t.bass[pos] == 0 ? chord : (t.bass[pos] == 1 ? chord + 4 : chord + 7);
    add_note(degree_note(t, d) - 24, 0.55, sixteenth * 3, 0, -0.2f);
  }
  if (t.arp[pos] >= 0) {
    add_note(degree_note(t, tones[t.arp[pos]]) + 12, 0.32 * t.lead, sixteenth * 1.6, 1,
             pos % 2 == 0 ? 0.35f : -0.35f);
  }
  if (pos == 0) {
    for (int k = 0; k < 3; ++k)
      add_note(degree_note(t, tones[k]), 0.16 * t.pad, sixteenth * 15, 2, 0);
  }
  if (t.kick > 0 && pos % 4 == 0) add_note(36, 0.5 * t.kick, 0.09, 0, 0);  // a soft kick
  until_step_ = static_cast<std::int64_t>(std::llround(sixteenth * kSampleRate));
  ++step_;
}

void Music::render_add(std::span<float> out, float gain) {
  const std::size_t frames = out.size() / 2;
  for (std::size_t i = 0; i < frames; ++i) {
    if (theme_ != kNoTheme && until_step_-- <= 0) start_step();
    float l = 0, r = 0;
    for (Note& n : notes_) {
      // A 5 ms attack, then the decay.
      const double attack = std::min(1.0, static_cast<double>(n.age) / (0.005 * kSampleRate));
      double v = std::sin(n.phase);
      if (n.timbre == 0) v += 0.3 * std::sin(3 * n.phase);
      if (n.timbre == 1) v += 0.33 * std::sin(3 * n.phase) + 0.2 * std::sin(5 * n.phase);
      const auto s = static_cast<float>(v * n.amp * attack);
      l += s * n.left;
      r += s * n.right;
      n.phase = std::fmod(n.phase + n.step, kTwoPi);
      n.amp *= n.decay;
      ++n.age;
    }
    out[2 * i] += l * gain;
    out[2 * i + 1] += r * gain;
    if (i % 256 == 255) {
      std::erase_if(notes_, [](const Note& n) { return n.age >= n.length; });
    }
  }
  std::erase_if(notes_, [](const Note& n) { return n.age >= n.length; });
}

}  // namespace pinball::view
