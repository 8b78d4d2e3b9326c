// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// --wav: the session's sound rendered offscreen on the virtual clock (see sound_render.hpp),
// written through ALSA's file plugin (audio_alsa.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "audio_device.hpp"
#include "pinball/core/check.hpp"
#include "pinball/view/front_end.hpp"
#include "pinball/view/sound_render.hpp"
#include "pinball/view/sound_synth.hpp"

namespace pinball::view {

namespace {

constexpr std::int64_t kFramesPerVideoFrame = kSampleRate / 60;
static_assert(kSampleRate % 60 == 0);

std::int64_t sample_at(double t) {
  return static_cast<std::int64_t>(std::llround(t * kSampleRate));
}

// Plays cues at their exact times into `out`, which is rendered up to `rendered`.
class OfflineMixer {
 public:
  OfflineMixer(std::int64_t frames, int volume, int music_volume = 0)
      : out_(static_cast<std::size_t>(frames) * 2),
        volume_(volume_gain(volume)),
        music_(volume_gain(music_volume) * kMusicLevel) {
    mixer_.set_gain(volume_, true);
    mixer_.set_music_gain(music_, true);
  }
  void set_muted(bool muted) {
    mixer_.set_gain(muted ? 0.0f : volume_, rendered_ == 0);
    mixer_.set_music_gain(muted ? 0.0f : music_, rendered_ == 0);
  }
  void set_music(int theme) { mixer_.set_music(theme); }
  void play(const SoundCue& c) { mixer_.play(c, sample_at(c.time) - rendered_); }
  void render_to(std::int64_t end) {
    end = std::min<std::int64_t>(end, static_cast<std::int64_t>(out_.size() / 2));
    if (end <= rendered_) return;
    mixer_.render(std::span<std::int16_t>(out_).subspan(
        static_cast<std::size_t>(2 * rendered_), static_cast<std::size_t>(2 * (end - rendered_))));
    rendered_ = end;
  }
  std::vector<std::int16_t> take() { return std::move(out_); }

 private:
  Mixer mixer_;
  std::vector<std::int16_t> out_;
  float volume_, music_;
  std::int64_t rendered_ = 0;
};

}  // namespace

std::vector<std::int16_t> render_session_sound(Session& session, int frames, int volume,
                                               std::vector<SoundCue>* cues,
                                               const std::function<void(int)>& on_frame,
                                               int music_volume) {
  if (frames < 1) throw UserError("--frames must be at least 1");
  OfflineMixer mix(frames * kFramesPerVideoFrame, volume, music_volume);
  for (int f = 1; f <= frames; ++f) {
    if (f > 1) session.advance(1.0 / 60);
    mix.set_muted(session.muted());
    mix.set_music(session.music_theme());
    const std::vector<SoundCue> made = session.take_cues();
    for (const SoundCue& c : made) mix.play(c);  // ignored while muted
    if (cues) cues->insert(cues->end(), made.begin(), made.end());
    mix.render_to(sample_at(session.wall_time()));
    if (on_frame) on_frame(f);
  }
  mix.render_to(frames * kFramesPerVideoFrame);
  return mix.take();
}

std::vector<std::int16_t> render_cues(std::span<const SoundCue> cues, std::int64_t frames,
                                      int volume) {
  std::vector<SoundCue> sorted(cues.begin(), cues.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const SoundCue& a, const SoundCue& b) { return a.time < b.time; });
  OfflineMixer mix(frames, volume);
  for (const SoundCue& c : sorted) {
    mix.render_to(sample_at(c.time));
    mix.play(c);
  }
  mix.render_to(frames);
  return mix.take();
}

int run_wav(Session& session, const FrontEndOptions& o) {
  const auto on_frame = [&](int f) {
    if (o.status) std::printf("frame %d %s\n", f, session.status().c_str());
  };
  const std::vector<std::int16_t> sound =
      render_session_sound(session, o.frames, o.volume, nullptr, on_frame, o.music_volume);
  std::fflush(stdout);
  session.finish();
  write_wav_file(o.wav, sound, kSampleRate);
  return 0;
}

}  // namespace pinball::view
