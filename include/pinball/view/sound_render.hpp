// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Offline sound: a session's sound rendered on the screenshot mode's virtual 60 Hz clock
// through the same mixer the live output uses, each cue starting at its exact time; and the
// WAV writer behind `--wav`. No display and no sound card needed.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "pinball/view/session.hpp"
#include "pinball/view/sound_cues.hpp"

namespace pinball::view {

// Runs `session` for `frames` frames of 1/60 s each (as run_screenshot does: frame 1 is the
// session as it is, each later one advances it 1/60 s) and returns the mixed sound of that
// run: frames * 800 interleaved stereo S16 frames at 48 kHz, sample n sounding at session
// wall time n / 48000 s. Silent while the session is muted; `volume` 0..100. `cues`, if not
// null, receives every cue the session made; `on_frame(f)` runs after frame f.
// `music_volume` 0..100: the music of the session's theme (Session::music_theme) at that
// volume, as the live output plays it (0: none).
std::vector<std::int16_t> render_session_sound(Session& session, int frames, int volume,
                                               std::vector<SoundCue>* cues = nullptr,
                                               const std::function<void(int)>& on_frame = {},
                                               int music_volume = 0);

// Mixes `cues` through the same mixer, each starting at its time (seconds from sample 0),
// into `frames` interleaved stereo S16 frames at 48 kHz (tests: one cue alone, levels).
std::vector<std::int16_t> render_cues(std::span<const SoundCue> cues, std::int64_t frames,
                                      int volume);

}  // namespace pinball::view
