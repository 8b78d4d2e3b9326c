// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The mixer: voices with level and constant-power pan, a peak limiter, the master gain.
// See sound_synth.hpp.
#include <algorithm>
#include <cmath>

#include "pinball/view/sound_synth.hpp"

namespace pinball::view {

namespace {
constexpr float kVoiceHeadroom = 0.7f;  // one voice at level 1 peaks at 0.7 before the limiter
// Limiter release time constant and master gain ramp (per-sample smoothing factors).
const float kLimiterRelease = 1.0f - std::exp(-1.0f / (0.08f * kSampleRate));
const float kGainRamp = 1.0f - std::exp(-1.0f / (0.0015f * kSampleRate));
constexpr float kPi = 3.14159265f;

float finite_or(float v, float fallback) {
  return std::isfinite(v) ? v : fallback;
}
}  // namespace

Mixer::Mixer(const SoundBank& bank, int max_voices)
    : bank_(bank), max_voices_(static_cast<std::size_t>(std::max(1, max_voices))) {
  voices_.reserve(max_voices_);
}

void Mixer::play(const SoundCue& cue, std::int64_t delay) {
  if (target_ <= 0) return;
  const int k = static_cast<int>(cue.kind);
  if (k < 0 || k >= kCueKindCount) return;
  const float level = std::clamp(finite_or(cue.level, 0), 0.0f, 1.0f);
  if (level <= 0) return;
  const float pan = std::clamp(finite_or(cue.pan, 0), -1.0f, 1.0f);
  Voice v;
  v.samples = &bank_.sound(cue.kind, variant_[k]++);
  v.delay = std::max<std::int64_t>(0, delay);
  const float angle = (pan + 1) * kPi / 4;  // constant power: left^2 + right^2 = 1
  v.left = level * kVoiceHeadroom * std::cos(angle);
  v.right = level * kVoiceHeadroom * std::sin(angle);
  v.serial = serial_++;
  if (voices_.size() >= max_voices_) {
    auto oldest =
        std::min_element(voices_.begin(), voices_.end(),
                         [](const Voice& a, const Voice& b) { return a.serial < b.serial; });
    *oldest = v;
  } else {
    voices_.push_back(v);
  }
}

void Mixer::set_gain(float gain, bool at_once) {
  target_ = std::clamp(finite_or(gain, 0), 0.0f, 1.0f);
  if (at_once) gain_ = target_;
}

float Mixer::take_min_limiter_gain() {
  const float g = min_limiter_;
  min_limiter_ = limiter_;
  return g;
}

void Mixer::set_music_gain(float gain, bool at_once) {
  music_target_ = std::clamp(finite_or(gain, 0), 0.0f, 1.0f);
  if (at_once) music_gain_ = music_target_;
}

void Mixer::add_music(std::span<float> out) {
  if (music_target_ <= 0 && music_gain_ <= 0) return;
  const std::size_t frames = out.size() / 2;
  music_mix_.assign(out.size(), 0.0f);
  music_.render_add(std::span<float>(music_mix_), 1.0f);
  for (std::size_t i = 0; i < frames; ++i) {
    music_gain_ += (music_target_ - music_gain_) * kGainRamp;
    if (std::abs(music_target_ - music_gain_) < 1e-5f) music_gain_ = music_target_;
    float& l = out[2 * i];
    float& r = out[2 * i + 1];
    l += finite_or(music_mix_[2 * i], 0) * music_gain_;
    r += finite_or(music_mix_[2 * i + 1], 0) * music_gain_;
    // The sum's own limiter: the effects were limited before their gain.
    const float peak = std::max(std::abs(l), std::abs(r));
    const float want = peak > kLimiterCeiling ? kLimiterCeiling / peak : 1.0f;
    music_limiter_ =
        want < music_limiter_ ? want : music_limiter_ + (want - music_limiter_) * kLimiterRelease;
    l *= music_limiter_;
    r *= music_limiter_;
  }
}

void Mixer::render(std::span<float> out) {
  render_effects(out);
  add_music(out);
}

void Mixer::render_effects(std::span<float> out) {
  const std::size_t frames = out.size() / 2;
  std::fill(out.begin(), out.end(), 0.0f);
  if (target_ <= 0 && gain_ <= 0) {
    voices_.clear();  // muted: nothing plays, and nothing is left to resume
    return;
  }
  for (Voice& v : voices_) {
    std::size_t i = 0;
    if (v.delay > 0) {
      const auto skip = static_cast<std::size_t>(std::min<std::int64_t>(v.delay, frames));
      v.delay -= static_cast<std::int64_t>(skip);
      i = skip;
    }
    const std::vector<float>& s = *v.samples;
    for (; i < frames && v.pos < s.size(); ++i, ++v.pos) {
      out[2 * i] += s[v.pos] * v.left;
      out[2 * i + 1] += s[v.pos] * v.right;
    }
  }
  std::erase_if(voices_, [](const Voice& v) { return v.delay == 0 && v.pos >= v.samples->size(); });
  for (std::size_t i = 0; i < frames; ++i) {
    float& l = out[2 * i];
    float& r = out[2 * i + 1];
    l = finite_or(l, 0);
    r = finite_or(r, 0);
    // Peak limiter: instant attack (no sample ever exceeds the ceiling), smooth release.
    const float peak = std::max(std::abs(l), std::abs(r));
    const float want = peak > kLimiterCeiling ? kLimiterCeiling / peak : 1.0f;
    limiter_ = want < limiter_ ? want : limiter_ + (want - limiter_) * kLimiterRelease;
    min_limiter_ = std::min(min_limiter_, limiter_);
    gain_ += (target_ - gain_) * kGainRamp;
    if (std::abs(target_ - gain_) < 1e-5f) gain_ = target_;
    const float g = limiter_ * gain_;
    l *= g;
    r *= g;
  }
  if (target_ <= 0 && gain_ <= 0) voices_.clear();  // faded out: nothing left to resume
}

void Mixer::render(std::span<std::int16_t> out) {
  mix_.resize(out.size());
  render(std::span<float>(mix_));
  for (std::size_t i = 0; i < out.size(); ++i) {
    const float v = std::clamp(mix_[i], -1.0f, 1.0f) * 32767.0f;
    out[i] = static_cast<std::int16_t>(std::lrint(v));
  }
}

}  // namespace pinball::view
