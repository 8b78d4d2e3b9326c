// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The live sound: a mixer thread that opens the audio device, takes cues from a lock-free
// queue, mixes them (sound_synth.hpp) and writes periods of about 5 ms, three of them
// buffered. The frame loop only pushes cues and flips the mute flag: it never waits on
// audio, not even for the device to open. Without a device it stays silent and says so once.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "pinball/view/sound_cues.hpp"

namespace pinball::view {

class AudioDevice;
class Mixer;

struct SoundSettings {
  std::string device = "default";  // ALSA PCM name; empty: no sound at all
  std::string off_reason;          // why `device` is empty, for the one-line message
  int volume = 70;                 // 0..100
  int music_volume = 0;            // 0..100 (--music-volume)
  bool muted = false;
  int period = 240;  // frames per period asked for (5 ms at 48 kHz)
  int periods = 3;   // periods buffered asked for
};

// The device from the environment: PINBALL_AUDIO unset or empty is "default"; "none",
// "off" or "0" turns sound off; anything else is an ALSA PCM name ("null", "hw:0", ...).
SoundSettings sound_settings_from_env(int volume, bool muted, int music_volume = 0);

// What the mixer thread measured: for each cue played at once (not scheduled for later),
// the time from when it was made (at the latest) until its first sample is due at the DAC:
// queue wait + the rest of the period being mixed + the device's delay (snd_pcm_delay).
struct SoundReport {
  bool opened = false;
  std::string device;
  bool paced = true;  // false: the device has no clock (ALSA null); its delay is emulated
  int period = 0, buffer = 0;
  std::int64_t cues = 0;     // taken from the queue
  std::int64_t dropped = 0;  // not queued: the queue was full
  std::int64_t stale = 0;    // taken but not played: over 100 ms late (the device stalled)
  int underruns = 0;
  std::int64_t sleeps = 0;         // times the device was paused because nothing sounded
  std::vector<double> latency_ms;  // per measured cue
  std::int64_t unmeasured = 0;     // cues played before the device reported a delay
};

class SoundOutput {
 public:
  using Clock = std::chrono::steady_clock;

  // Starts the mixer thread, which opens the device. If there is none (or it cannot be
  // opened, or settings.device is empty), `say` gets one line, "pinball: sound: no audio
  // device (why); playing silent", and everything else here does nothing. Never throws for
  // audio reasons.
  SoundOutput(SoundSettings settings, std::function<void(const std::string&)> say);
  // Stops the thread (within about 20 ms) and closes the device.
  ~SoundOutput();
  SoundOutput(const SoundOutput&) = delete;
  SoundOutput& operator=(const SoundOutput&) = delete;

  // Queues cues made no later than `made`; `now` is the session wall time, so a cue whose
  // time lies ahead starts that much later, the others at once. Lock-free, never blocks;
  // a full queue drops cues (counted).
  void push(std::span<const SoundCue> cues, double now, Clock::time_point made);
  // Mute on or off (fades within about 5 ms; cues pushed while muted are dropped). Muting
  // silences the music too.
  void set_muted(bool muted);
  // The music's theme (music.hpp; kNoTheme: none), taken by the mixer thread each period.
  void set_music(int theme);
  // True once the device is open and playing.
  bool playing() const { return playing_.load(std::memory_order_acquire); }
  // A copy of the measurements so far.
  SoundReport report() const;
  // One line for --stats: cues, latency median / p99 / max, device, period, buffer.
  std::string report_line() const;

 private:
  struct Item {
    SoundCue cue;
    double delay = 0;       // s after `made` at which it should start
    std::int64_t made = 0;  // Clock ticks
  };
  static constexpr std::size_t kQueue = 1024;  // a power of two

  struct Taken {
    std::int64_t count = 0, stale = 0;
  };
  void run();
  void play(AudioDevice& dev);
  // Pops this period's cues into the mixer; `started`: made-times of those starting now.
  Taken take_cues(Mixer& mixer, bool muted, std::vector<std::int64_t>& started);
  void record(const Taken& taken, const std::vector<std::int64_t>& started, std::int64_t now,
              double dac_delay, int underruns);
  // Pauses the device and sleeps until a cue is pushed or the output stops.
  void sleep_while_quiet(AudioDevice& dev);
  bool pop(Item& item);

  SoundSettings settings_;
  std::function<void(const std::string&)> say_;
  std::vector<Item> ring_;
  std::atomic<std::size_t> head_{0}, tail_{0};  // head_: next to write; tail_: next to read
  std::atomic<bool> stop_{false}, muted_{false}, playing_{false};
  std::atomic<int> music_{-1};  // kNoTheme
  std::atomic<std::int64_t> dropped_{0};
  std::atomic<bool> idle_{false};       // the thread sleeps in sleep_while_quiet()
  std::atomic<std::uint32_t> wake_{0};  // bumped (and notified) to wake it
  mutable std::mutex report_mutex_;
  SoundReport report_;
  std::thread thread_;
};

}  // namespace pinball::view
