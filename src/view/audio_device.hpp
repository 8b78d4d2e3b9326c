// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The audio output backend, private to the view: a playback device that takes 48 kHz
// interleaved stereo S16 frames, and the WAV file writer. audio_alsa.cpp implements both and
// is the only file that includes the audio library (ALSA).
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>

namespace pinball::view {

// The device failed while playing (unplugged, server gone). what(): one line.
class AudioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AudioDevice {
 public:
  virtual ~AudioDevice() = default;
  // The device (or plugin) it is, e.g. "default (ALSA pcm type ioplug)".
  virtual const std::string& description() const = 0;
  virtual int period_frames() const = 0;  // frames per period, as the device granted it
  virtual int buffer_frames() const = 0;  // frames the device buffers at most
  // False for a device that takes data as fast as it is given (ALSA's null): it has no
  // clock, so the caller must pace itself and compute the delay itself.
  virtual bool paced() const = 0;
  // Waits up to `timeout_ms` until at least a period can be written; true if so.
  // Recovers from underruns; throws AudioError if the device is gone.
  virtual bool wait(int timeout_ms) = 0;
  // Writes as many of the frames (interleaved left, right) as fit without waiting; returns
  // how many frames went. Recovers from underruns; throws AudioError if the device is gone.
  virtual int write(std::span<const std::int16_t> frames) = 0;
  // Frames between the end of what was written and the DAC (snd_pcm_delay); -1 if unknown.
  virtual long delay() = 0;
  // Underruns recovered from so far.
  virtual int underruns() const = 0;
  // Stops playing for a while (paused where the device can pause, else stopped) and starts
  // again: while nothing sounds, the mixer thread sleeps instead of writing silence.
  virtual void suspend() = 0;
  virtual void resume() = 0;
};

// Opens playback device `name` (an ALSA PCM name: "default", "null", "hw:0", "pulse", ...)
// at `rate` Hz, asking for periods of `period` frames, `periods` of them buffered. Never
// waits for a busy device. Returns nullptr and sets `why` (one line) if it cannot.
std::unique_ptr<AudioDevice> open_audio_device(const std::string& name, int rate, int period,
                                               int periods, std::string& why);

// Writes `frames` (interleaved stereo S16 at `rate` Hz) to `path` as a WAV file, through
// ALSA's own `file` PCM plugin over its `null` device, then moves it into place atomically
// (write_file_atomic). Throws UserError if the file cannot be written.
void write_wav_file(const std::string& path, std::span<const std::int16_t> frames, int rate);

}  // namespace pinball::view
