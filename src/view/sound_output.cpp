// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The live sound's mixer thread (see sound_output.hpp). The frame loop and this thread share
// only a single-producer single-consumer ring of cues and a few atomics.
#include "pinball/view/sound_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "audio_device.hpp"
#include "pinball/view/sound_synth.hpp"

namespace pinball::view {

namespace {

using Clock = SoundOutput::Clock;

std::int64_t ticks(Clock::time_point t) {
  return t.time_since_epoch().count();
}
double seconds(std::int64_t from, std::int64_t to) {
  return std::chrono::duration<double>(Clock::duration(to - from)).count();
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::llround(p * static_cast<double>(v.size() - 1)));
  return v[std::min(i, v.size() - 1)];
}

// Emulates a DAC clock for a device that has none (ALSA's null takes everything at once): the
// thread may run at most one buffer ahead of the wall clock, and the delay is how far ahead
// it is.
class Pacer {
 public:
  explicit Pacer(int buffer) : buffer_(buffer) {}
  // Sleeps until a period fits in the emulated buffer; returns false if asked to stop.
  bool wait(int period, const std::atomic<bool>& stop) {
    while (!stop.load(std::memory_order_relaxed)) {
      const double ahead = delay_frames();
      if (ahead < 0) {  // fell behind (the thread was not scheduled): start again from now
        restart();
        return true;
      }
      if (ahead + period <= buffer_) return true;
      const double wait_s = std::min(0.02, (ahead + period - buffer_) / kSampleRate);
      std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
    }
    return false;
  }
  void wrote(int frames) { written_ += frames; }
  void restart() {
    start_ = Clock::now();
    written_ = 0;
  }
  double delay_frames() const {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    return static_cast<double>(written_) - elapsed * kSampleRate;
  }

 private:
  int buffer_;
  Clock::time_point start_ = Clock::now();
  std::int64_t written_ = 0;
};

constexpr std::size_t kMaxLatencySamples = 200000;
constexpr int kMaxCuesPerPeriod = 32;
// A cue due this long ago is dropped, not played: after a stall (a device that takes a
// second to start, a machine that froze) a burst of old sounds would be out of step.
constexpr double kMaxCueAge = 0.1;
// After this long with nothing sounding the device is paused and the thread sleeps until a
// cue comes (an idle or paused game uses no CPU, as without sound).
constexpr auto kSleepWhenQuiet = std::chrono::seconds(2);

}  // namespace

SoundSettings sound_settings_from_env(int volume, bool muted, int music_volume) {
  SoundSettings s;
  s.volume = volume;
  s.music_volume = music_volume;
  s.muted = muted;
  const char* env = std::getenv("PINBALL_AUDIO");
  const std::string v = env ? env : "";
  if (v == "none" || v == "off" || v == "0") {
    s.device.clear();
    s.off_reason = "PINBALL_AUDIO=" + v;
  } else if (!v.empty()) {
    s.device = v;
  }
  return s;
}

SoundOutput::SoundOutput(SoundSettings settings, std::function<void(const std::string&)> say)
    : settings_(std::move(settings)), say_(std::move(say)), ring_(kQueue) {
  muted_ = settings_.muted;
  thread_ = std::thread([this] { run(); });
}

SoundOutput::~SoundOutput() {
  stop_ = true;
  wake_.fetch_add(1);
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void SoundOutput::push(std::span<const SoundCue> cues, double now, Clock::time_point made) {
  if (cues.empty() || muted_.load(std::memory_order_relaxed)) return;
  std::size_t head = head_.load(std::memory_order_relaxed);
  for (const SoundCue& c : cues) {
    if (head - tail_.load(std::memory_order_acquire) >= kQueue) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    ring_[head % kQueue] = Item{c, std::max(0.0, c.time - now), ticks(made)};
    ++head;
    head_.store(head);
  }
  if (idle_.load()) {  // the mixer thread sleeps while nothing sounds: wake it
    wake_.fetch_add(1);
    wake_.notify_one();
  }
}

bool SoundOutput::pop(Item& item) {
  const std::size_t tail = tail_.load(std::memory_order_relaxed);
  if (tail == head_.load(std::memory_order_acquire)) return false;
  item = ring_[tail % kQueue];
  tail_.store(tail + 1, std::memory_order_release);
  return true;
}

void SoundOutput::run() {
  const auto silent = [this](const std::string& why) {
    if (say_) say_("pinball: sound: no audio device (" + why + "); playing silent");
  };
  if (settings_.device.empty()) {
    silent(settings_.off_reason.empty() ? "sound turned off" : settings_.off_reason);
    return;
  }
  std::string why;
  std::unique_ptr<AudioDevice> dev =
      open_audio_device(settings_.device, kSampleRate, settings_.period, settings_.periods, why);
  if (!dev) {
    silent(why);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(report_mutex_);
    report_.opened = true;
    report_.device = dev->description();
    report_.paced = dev->paced();
    report_.period = dev->period_frames();
    report_.buffer = dev->buffer_frames();
  }
  try {
    play(*dev);
  } catch (const AudioError& e) {
    if (say_) {
      say_(std::string("pinball: sound: the audio device failed (") + e.what() +
           "); playing silent");
    }
  }
  playing_.store(false, std::memory_order_release);
}

void SoundOutput::play(AudioDevice& dev) {
  const int period = dev.period_frames();
  Mixer mixer(sound_bank());  // the bank is synthesised here, never in the frame loop
  const float volume = volume_gain(settings_.volume);
  const float music = volume_gain(settings_.music_volume) * kMusicLevel;
  mixer.set_gain(muted_ ? 0.0f : volume, true);
  mixer.set_music_gain(muted_ ? 0.0f : music, true);
  Pacer pacer(dev.buffer_frames());
  std::vector<std::int16_t> buf(static_cast<std::size_t>(period) * 2);
  std::vector<std::int64_t> started;  // made-times of the cues starting in this period
  auto quiet_since = Clock::now();
  playing_.store(true, std::memory_order_release);
  while (!stop_.load(std::memory_order_relaxed)) {
    if (dev.paced() ? !dev.wait(20) : !pacer.wait(period, stop_)) continue;
    const bool muted = muted_.load(std::memory_order_relaxed);
    mixer.set_gain(muted ? 0.0f : volume);
    mixer.set_music(music_.load(std::memory_order_relaxed));
    mixer.set_music_gain(muted ? 0.0f : music);
    started.clear();
    const Taken taken = take_cues(mixer, muted, started);
    mixer.render(std::span<std::int16_t>(buf));
    for (int done = 0; done < period && !stop_.load(std::memory_order_relaxed);) {
      done +=
          dev.write(std::span<const std::int16_t>(buf).subspan(2 * static_cast<std::size_t>(done)));
      if (done < period && dev.paced()) dev.wait(20);
    }
    pacer.wrote(period);
    // This period's first frame reaches the DAC after the device's delay less the period.
    const double delay = dev.paced() ? static_cast<double>(dev.delay()) : pacer.delay_frames();
    const auto now = Clock::now();
    // (The emulated clock of a device without one starts with the first frame written.)
    const double dac = dev.paced() ? (delay - period) / kSampleRate
                                   : std::max(0.0, (delay - period) / kSampleRate);
    record(taken, started, ticks(now), dac, dev.underruns());
    if (taken.count > 0 || mixer.voices() > 0 || mixer.music_sounding()) {
      quiet_since = now;
    } else if (now - quiet_since > kSleepWhenQuiet) {
      sleep_while_quiet(dev);
      pacer.restart();
      quiet_since = Clock::now();
    }
  }
}

SoundOutput::Taken SoundOutput::take_cues(Mixer& mixer, bool muted,
                                          std::vector<std::int64_t>& started) {
  Taken t;
  Item it;
  const std::int64_t now = ticks(Clock::now());
  while (t.count < kMaxCuesPerPeriod && pop(it)) {
    ++t.count;
    if (muted) continue;
    const double late = seconds(it.made, now) - it.delay;  // < 0: due later
    if (late > kMaxCueAge) {
      ++t.stale;
      continue;
    }
    const auto delay = static_cast<std::int64_t>(std::llround(std::max(0.0, -late) * kSampleRate));
    mixer.play(it.cue, delay);
    if (delay == 0) started.push_back(it.made);
  }
  return t;
}

void SoundOutput::record(const Taken& taken, const std::vector<std::int64_t>& started,
                         std::int64_t now, double dac_delay, int underruns) {
  std::lock_guard<std::mutex> lock(report_mutex_);
  report_.cues += taken.count;
  report_.stale += taken.stale;
  report_.underruns = underruns;
  for (std::int64_t made : started) {
    // A device that reports less delay than the period just written has not started yet
    // (PulseAudio's plugin says 0 then): its delay says nothing about when this is heard.
    if (dac_delay < 0) {
      ++report_.unmeasured;
    } else if (report_.latency_ms.size() < kMaxLatencySamples) {
      report_.latency_ms.push_back(1000 * (seconds(made, now) + dac_delay));
    }
  }
}

void SoundOutput::sleep_while_quiet(AudioDevice& dev) {
  dev.suspend();
  {
    std::lock_guard<std::mutex> lock(report_mutex_);
    ++report_.sleeps;
  }
  // Store-load handshake with push(): it stores the cue, then reads idle_; this stores
  // idle_, then reads the queue (both sequentially consistent), so one of them sees the
  // other and a cue never waits here unnoticed.
  idle_.store(true);
  // Music wanted (a theme, not muted, a music volume) wakes it too (set_music, set_muted).
  const auto music_wanted = [this] {
    return settings_.music_volume > 0 && music_.load() != kNoTheme && !muted_.load();
  };
  while (!stop_.load() && head_.load() == tail_.load(std::memory_order_relaxed) &&
         !music_wanted()) {
    const std::uint32_t w = wake_.load();
    if (stop_.load() || head_.load() != tail_.load(std::memory_order_relaxed) || music_wanted())
      break;
    wake_.wait(w);
  }
  idle_.store(false);
  dev.resume();
}

void SoundOutput::set_muted(bool muted) {
  if (muted_.exchange(muted, std::memory_order_relaxed) && !muted && idle_.load()) {
    wake_.fetch_add(1);  // unmuted while asleep: the music (if any) plays on
    wake_.notify_all();
  }
}

void SoundOutput::set_music(int theme) {
  if (music_.exchange(theme) == theme) return;
  if (idle_.load()) {  // asleep in sleep_while_quiet: wake it for the new theme
    wake_.fetch_add(1);
    wake_.notify_all();
  }
}

SoundReport SoundOutput::report() const {
  std::lock_guard<std::mutex> lock(report_mutex_);
  SoundReport r = report_;
  r.dropped = dropped_.load(std::memory_order_relaxed);
  return r;
}

std::string SoundOutput::report_line() const {
  const SoundReport r = report();
  if (!r.opened) return "pinball: sound: no audio device, nothing measured";
  char buf[512];
  const auto& l = r.latency_ms;
  std::snprintf(buf, sizeof buf,
                "pinball: sound: %lld cues, event to DAC (%zu measured, %lld while the device "
                "started) median %.1f ms, p99 %.1f "
                "ms, max %.1f ms; device %s%s, period %d frames (%.1f ms), buffer %d (%.1f ms), "
                "%d underruns, %lld dropped (queue full), %lld dropped (over 100 ms late), "
                "paused %lld times while quiet",
                static_cast<long long>(r.cues), l.size(), static_cast<long long>(r.unmeasured),
                percentile(l, 0.5), percentile(l, 0.99),
                l.empty() ? 0.0 : *std::max_element(l.begin(), l.end()), r.device.c_str(),
                r.paced ? "" : " (no clock: its delay emulated)", r.period,
                1000.0 * r.period / kSampleRate, r.buffer, 1000.0 * r.buffer / kSampleRate,
                r.underruns, static_cast<long long>(r.dropped), static_cast<long long>(r.stale),
                static_cast<long long>(r.sleeps));
  return buf;
}

}  // namespace pinball::view
