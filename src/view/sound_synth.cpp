// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The synthesiser (each cue kind as a few layers of tones and band-passed noise) and the
// mixer (voices, constant-power pan, peak limiter, master gain). See sound_synth.hpp.
#include "pinball/view/sound_synth.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "pinball/core/rng.hpp"

namespace pinball::view {

namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kRate = kSampleRate;

// One component of a sound: a tone (a sine, or a buzz of odd harmonics, whose pitch glides
// from f0 towards f1) or a band of noise (centre f0, quality q), under an envelope: a linear
// rise over `attack`, flat for `hold`, then an exponential decay with time constant `decay`.
// `amp` is the layer's peak.
struct Layer {
  bool noise = false;
  double start = 0;  // s
  double f0 = 0, f1 = 0, glide = 0;
  double amp = 1;
  double attack = 0.001, hold = 0, decay = 0.05;
  int harmonics = 1;  // tones: odd harmonics 1, 3, 5, ... up to this, at 1/n
  double q = 1;       // noise: band-pass quality
};

Layer tone(double start, double f0, double f1, double glide, double amp, double attack, double hold,
           double decay, int harmonics = 1) {
  return Layer{false, start, f0, f1, glide, amp, attack, hold, decay, harmonics, 1};
}
Layer bell(double start, double f, double amp, double decay, double hold = 0) {
  return tone(start, f, f, 0, amp, 0.001, hold, decay);
}
Layer noise(double start, double centre, double q, double amp, double attack, double decay) {
  return Layer{true, start, centre, centre, 0, amp, attack, 0, decay, 1, q};
}

double envelope_end(const Layer& l) {
  return l.start + l.attack + l.hold + 6 * l.decay;  // e^-6: -52 dB
}

// Band-passed white noise, normalised to peak 1 (RBJ band-pass, 0 dB peak gain).
std::vector<float> noise_band(std::size_t n, double centre, double q, Rng& rng) {
  const double w0 = kTwoPi * std::min(centre, 0.45 * kRate) / kRate;
  const double alpha = std::sin(w0) / (2 * q), a0 = 1 + alpha;
  const double b0 = alpha / a0, b2 = -alpha / a0, a1 = -2 * std::cos(w0) / a0,
               a2 = (1 - alpha) / a0;
  std::vector<float> out(n);
  double x1 = 0, x2 = 0, y1 = 0, y2 = 0, peak = 1e-12;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = rng.uniform(-1, 1);
    const double y = b0 * x + b2 * x2 - a1 * y1 - a2 * y2;
    x2 = x1;
    x1 = x;
    y2 = y1;
    y1 = y;
    out[i] = static_cast<float>(y);
    peak = std::max(peak, std::abs(y));
  }
  for (float& v : out) v = static_cast<float>(v / peak);
  return out;
}

void add_layer(std::vector<double>& out, const Layer& l, Rng& rng) {
  const auto begin = static_cast<std::size_t>(std::llround(l.start * kRate));
  const auto end = std::min(out.size(), static_cast<std::size_t>(envelope_end(l) * kRate));
  if (end <= begin) return;
  const std::size_t n = end - begin;
  std::vector<float> band;
  if (l.noise) band = noise_band(n, l.f0, l.q, rng);
  const double attack_n = std::max(1.0, l.attack * kRate), hold_n = l.hold * kRate;
  const double fall = std::exp(-1 / (l.decay * kRate));
  const double slide = l.glide > 0 ? std::exp(-1 / (l.glide * kRate)) : 0;
  double decay_env = 1, freq_off = l.f0 - l.f1, phase = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i);
    double env = 1;
    if (t < attack_n) {
      env = t / attack_n;
    } else if (t >= attack_n + hold_n) {
      env = decay_env;
      decay_env *= fall;
    }
    double v = 0;
    if (l.noise) {
      v = band[i];
    } else {
      const double f = l.f1 + freq_off;
      freq_off *= slide;
      for (int h = 1; h <= l.harmonics && h * f < 0.42 * kRate; h += 2) {
        v += std::sin(h * phase) / h;
      }
      phase = std::fmod(phase + kTwoPi * f / kRate, kTwoPi);
    }
    out[begin + i] += l.amp * env * v;
  }
}

struct Recipe {
  double loudness = 1;  // the sound's peak at level 1
  std::vector<Layer> layers;
};

Recipe notes(double loudness, std::initializer_list<double> freqs, double gap, double amp,
             double hold, double decay, int harmonics, double overtone) {
  Recipe r{loudness, {}};
  double t = 0;
  for (double f : freqs) {
    r.layers.push_back(tone(t, f, f, 0, amp, 0.003, hold, decay, harmonics));
    if (overtone > 0) r.layers.push_back(bell(t, 2 * f, overtone, decay * 0.5));
    t += gap;
  }
  return r;
}

// The mechanical sounds: solenoids, rubber, wood and steel.
Recipe mechanical_recipe(CueKind kind) {
  switch (kind) {
    case CueKind::kFlipperUp:  // coil thump, the plunger hitting its stop, a click, coil buzz
      return {0.8,
              {tone(0, 180, 90, 0.02, 1.0, 0.001, 0, 0.04, 3),
               tone(0, 620, 380, 0.008, 0.45, 0.0005, 0, 0.015),
               noise(0, 2600, 1.2, 0.6, 0.0003, 0.006), noise(0.004, 900, 2, 0.15, 0.002, 0.03)}};
    case CueKind::kFlipperDown:
      return {0.55,
              {tone(0, 150, 100, 0.015, 0.8, 0.001, 0, 0.022, 3),
               noise(0, 1800, 1.5, 0.45, 0.0003, 0.004)}};
    case CueKind::kFlipperStrike:
      return {
          0.6,
          {tone(0, 270, 185, 0.012, 0.8, 0.0005, 0, 0.02), noise(0, 1300, 1, 0.4, 0.0003, 0.005)}};
    case CueKind::kBumper:  // the bang, the body, and the ring of the steel skirt
      return {1.0,
              {noise(0, 1100, 0.7, 1.0, 0.0003, 0.014),
               tone(0, 260, 120, 0.02, 0.9, 0.001, 0, 0.05, 3), bell(0.001, 780, 0.28, 0.09),
               bell(0.001, 1927, 0.16, 0.06), bell(0.001, 3210, 0.08, 0.04)}};
    case CueKind::kSlingshot:
      return {
          0.9,
          {noise(0, 1500, 1, 1.0, 0.0003, 0.008), tone(0, 220, 110, 0.015, 0.8, 0.001, 0, 0.035, 3),
           tone(0, 640, 600, 0.02, 0.18, 0.001, 0, 0.03)}};
    case CueKind::kTarget:  // a struck bell: G6 with its inharmonic partials
      return {0.6,
              {noise(0, 4200, 1.5, 0.35, 0.0002, 0.003), bell(0, 1568, 0.55, 0.16),
               bell(0, 1568 * 2.76, 0.2, 0.08), bell(0, 1568 * 5.4, 0.08, 0.04)}};
    case CueKind::kDropTarget:
      return {0.8,
              {noise(0, 3000, 1.2, 0.6, 0.0002, 0.004),
               tone(0.002, 260, 120, 0.03, 0.8, 0.001, 0, 0.045, 3),
               noise(0.01, 500, 1, 0.2, 0.003, 0.025)}};
    case CueKind::kBankReset: {
      Recipe r{0.7, {}};
      for (double t : {0.0, 0.045, 0.09}) {
        r.layers.push_back(noise(t, 2200, 1.2, 0.6, 0.0002, 0.005));
        r.layers.push_back(tone(t, 190, 130, 0.01, 0.5, 0.001, 0, 0.02, 3));
      }
      return r;
    }
    case CueKind::kRollover:
      return {0.5,
              {noise(0, 5000, 1.5, 0.3, 0.0002, 0.002), bell(0.001, 2093, 0.35, 0.08),
               bell(0.001, 3136, 0.15, 0.05)}};
    case CueKind::kRubber:
      return {0.5,
              {noise(0, 950, 1.5, 0.6, 0.0003, 0.006),
               tone(0, 340, 300, 0.01, 0.35, 0.0005, 0, 0.012)}};
    case CueKind::kLaunch:  // thump, whoosh, the spring's ring
      return {0.8,
              {tone(0, 120, 65, 0.04, 1.0, 0.002, 0, 0.07, 3), noise(0, 650, 0.8, 0.35, 0.02, 0.1),
               tone(0.004, 520, 400, 0.08, 0.16, 0.003, 0, 0.12)}};
    case CueKind::kDrain:  // a falling "womp" in two octaves
      return {0.7,
              {tone(0, 330, 90, 0.16, 0.6, 0.01, 0, 0.2),
               tone(0, 165, 45, 0.16, 0.4, 0.01, 0, 0.2, 3), noise(0, 320, 1, 0.15, 0.005, 0.08)}};
    case CueKind::kNudge:  // the cabinet's thud and the rattle of its parts
      return {0.8,
              {tone(0, 95, 55, 0.04, 1.0, 0.003, 0, 0.07, 3), noise(0, 420, 1, 0.35, 0.002, 0.04),
               noise(0.005, 3000, 2, 0.12, 0.002, 0.02)}};
    default:
      return {};
  }
}

// The electronic sounds: chimes, fanfares and buzzers.
Recipe recipe(CueKind kind) {
  switch (kind) {
    case CueKind::kBonus:  // C6 E6 G6 C7
      return notes(0.55, {1047, 1319, 1568, 2093}, 0.07, 0.45, 0, 0.15, 1, 0.12);
    case CueKind::kBonusTick:
      return {0.45, {noise(0, 3500, 1.5, 0.5, 0.0002, 0.0025), bell(0, 1760, 0.4, 0.022)}};
    case CueKind::kExtraBall: {  // G5 C6 E6 G6 C7, the last one held
      Recipe r = notes(0.6, {784, 1047, 1319, 1568}, 0.08, 0.4, 0.04, 0.12, 3, 0);
      r.layers.push_back(tone(0.32, 2093, 2093, 0, 0.45, 0.003, 0.06, 0.35, 3));
      return r;
    }
    case CueKind::kSkillShot:  // a sweep up from 400 Hz, then a C7 ding
      return {0.6,
              {tone(0, 400, 1600, 0.08, 0.4, 0.005, 0.1, 0.08), bell(0.18, 2093, 0.5, 0.2),
               bell(0.18, 4186, 0.15, 0.08)}};
    case CueKind::kBallSaved:  // E6 then B6
      return notes(0.55, {1319, 1976}, 0.11, 0.45, 0.03, 0.15, 1, 0.1);
    case CueKind::kMultiplier:  // C6 G6, quick
      return notes(0.5, {1047, 1568}, 0.06, 0.45, 0.01, 0.07, 1, 0);
    case CueKind::kTiltWarning:  // a buzz of two close pitches (rough beating)
      return {0.5,
              {tone(0, 220, 220, 0, 0.5, 0.005, 0.18, 0.02, 7),
               tone(0, 226, 226, 0, 0.3, 0.005, 0.18, 0.02, 7)}};
    case CueKind::kTilt:
      return {0.6,
              {tone(0, 95, 55, 0.04, 0.7, 0.003, 0, 0.07, 3),
               tone(0, 110, 110, 0, 0.5, 0.01, 0.65, 0.04, 9),
               tone(0, 116.5, 116.5, 0, 0.4, 0.01, 0.65, 0.04, 9)}};
    case CueKind::kGameOver:  // E5 C5 A4, falling, plain sines
      return notes(0.55, {659, 523, 440}, 0.18, 0.45, 0.06, 0.2, 1, 0.08);
    default:
      return mechanical_recipe(kind);
  }
}

}  // namespace

std::vector<float> synthesize(CueKind kind, std::uint64_t seed) {
  const Recipe r = recipe(kind);
  double end = 0;
  for (const Layer& l : r.layers) end = std::max(end, envelope_end(l));
  std::vector<double> acc(static_cast<std::size_t>(std::min(end, 1.2) * kRate) + 1, 0.0);
  Rng rng(derive_seed(seed, static_cast<std::uint64_t>(kind)));
  for (const Layer& l : r.layers) add_layer(acc, l, rng);
  double peak = 1e-12;
  for (double v : acc) peak = std::max(peak, std::abs(v));
  std::vector<float> out(acc.size());
  const std::size_t fade = std::min<std::size_t>(96, out.size());  // the last 2 ms
  for (std::size_t i = 0; i < out.size(); ++i) {
    double v = acc[i] / peak * r.loudness;
    if (i + fade >= out.size()) v *= static_cast<double>(out.size() - 1 - i) / fade;
    out[i] = static_cast<float>(v);
  }
  return out;
}

SoundBank::SoundBank() {
  sounds_.reserve(static_cast<std::size_t>(kCueKindCount * kSoundVariants));
  for (int k = 0; k < kCueKindCount; ++k) {
    for (int v = 0; v < kSoundVariants; ++v) {
      sounds_.push_back(synthesize(static_cast<CueKind>(k), static_cast<std::uint64_t>(v + 1)));
    }
  }
}

const std::vector<float>& SoundBank::sound(CueKind kind, int variant) const {
  const int k = std::clamp(static_cast<int>(kind), 0, kCueKindCount - 1);
  const int v = ((variant % kSoundVariants) + kSoundVariants) % kSoundVariants;
  return sounds_[static_cast<std::size_t>(k * kSoundVariants + v)];
}

const SoundBank& sound_bank() {
  static const SoundBank bank;
  return bank;
}

float volume_gain(int volume) {
  const float v = static_cast<float>(std::clamp(volume, 0, 100)) / 100.0f;
  return v * v;
}

}  // namespace pinball::view
