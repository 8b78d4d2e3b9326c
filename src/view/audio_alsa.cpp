// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The ALSA backend: the only file that includes the audio library. A playback device opened
// without blocking (a busy device fails at once instead of hanging), 48 kHz S16 stereo, small
// periods; and WAV files written by ALSA's `file` plugin over its `null` device.
#include <alsa/asoundlib.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdarg>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <vector>

#include "audio_device.hpp"
#include "pinball/core/check.hpp"
#include "pinball/core/file.hpp"

namespace pinball::view {

namespace {

// ALSA prints its own errors ("ALSA lib confmisc.c:855:(parse_card) cannot find card '0'")
// to stderr; the front end says what matters in one line of its own instead.
void quiet_alsa(const char*, int, const char*, int, const char*, ...) {}
void silence_alsa_errors() {
  static std::once_flag once;
  std::call_once(once, [] { snd_lib_error_set_handler(quiet_alsa); });
}

std::string alsa_error(const std::string& what, int err) {
  return "ALSA '" + what + "': " + snd_strerror(err);
}

class AlsaDevice final : public AudioDevice {
 public:
  AlsaDevice(snd_pcm_t* pcm, std::string description, int period, int buffer)
      : pcm_(pcm), description_(std::move(description)), period_(period), buffer_(buffer) {
    paced_ = snd_pcm_type(pcm_) != SND_PCM_TYPE_NULL;
  }
  ~AlsaDevice() override {
    snd_pcm_drop(pcm_);
    snd_pcm_close(pcm_);
    snd_config_update_free_global();  // the configuration ALSA cached when it opened
  }
  AlsaDevice(const AlsaDevice&) = delete;
  AlsaDevice& operator=(const AlsaDevice&) = delete;

  const std::string& description() const override { return description_; }
  int period_frames() const override { return period_; }
  int buffer_frames() const override { return buffer_; }
  bool paced() const override { return paced_; }
  int underruns() const override { return underruns_; }

  bool wait(int timeout_ms) override {
    for (int tries = 0; tries < 3; ++tries) {
      const snd_pcm_sframes_t avail = snd_pcm_avail_update(pcm_);
      if (avail < 0) {
        recover(static_cast<int>(avail));
        continue;
      }
      if (avail >= period_) return true;
      const int r = snd_pcm_wait(pcm_, timeout_ms);
      if (r == 0) return false;
      if (r < 0) {
        recover(r);
        continue;
      }
      return true;
    }
    return false;
  }

  int write(std::span<const std::int16_t> frames) override {
    const auto n = static_cast<snd_pcm_uframes_t>(frames.size() / 2);
    for (int tries = 0; tries < 3; ++tries) {
      const snd_pcm_sframes_t w = snd_pcm_writei(pcm_, frames.data(), n);
      if (w >= 0) return static_cast<int>(w);
      if (w == -EAGAIN) return 0;
      recover(static_cast<int>(w));
    }
    return 0;
  }

  void suspend() override {
    // A pause resumes at once (PulseAudio: about 20 ms, where a restarted stream can take a
    // second or two to get going); devices that cannot pause are stopped and prepared again.
    paused_ = snd_pcm_state(pcm_) == SND_PCM_STATE_RUNNING && snd_pcm_pause(pcm_, 1) >= 0;
    if (!paused_) snd_pcm_drop(pcm_);
  }
  void resume() override {
    if (paused_ && snd_pcm_pause(pcm_, 0) >= 0) {
      paused_ = false;
      return;
    }
    paused_ = false;
    snd_pcm_drop(pcm_);
    const int err = snd_pcm_prepare(pcm_);
    if (err < 0) throw AudioError(alsa_error(description_, err));
  }

  long delay() override {
    snd_pcm_sframes_t d = 0;
    if (snd_pcm_delay(pcm_, &d) < 0) return -1;
    return static_cast<long>(d);
  }

 private:
  // Underrun (EPIPE) and suspend (ESTRPIPE) are recovered; anything else means the device
  // is gone.
  void recover(int err) {
    if (err == -EPIPE) ++underruns_;
    if (snd_pcm_recover(pcm_, err, 1) < 0) throw AudioError(alsa_error(description_, err));
  }

  snd_pcm_t* pcm_;
  std::string description_;
  int period_, buffer_;
  bool paced_ = true, paused_ = false;
  int underruns_ = 0;
};

// Sets 48 kHz (resampled by ALSA's plug layer where the hardware has another rate), S16
// stereo, and the period and buffer sizes nearest to those asked for.
int configure(snd_pcm_t* pcm, int rate, int& period, int& buffer) {
  snd_pcm_hw_params_t* hw = nullptr;
  snd_pcm_hw_params_alloca(&hw);
  int err = snd_pcm_hw_params_any(pcm, hw);
  if (err >= 0) err = snd_pcm_hw_params_set_rate_resample(pcm, hw, 1);
  if (err >= 0) err = snd_pcm_hw_params_set_access(pcm, hw, SND_PCM_ACCESS_RW_INTERLEAVED);
  if (err >= 0) err = snd_pcm_hw_params_set_format(pcm, hw, SND_PCM_FORMAT_S16_LE);
  if (err >= 0) err = snd_pcm_hw_params_set_channels(pcm, hw, 2);
  if (err >= 0) err = snd_pcm_hw_params_set_rate(pcm, hw, static_cast<unsigned>(rate), 0);
  snd_pcm_uframes_t p = static_cast<snd_pcm_uframes_t>(period);
  snd_pcm_uframes_t b = static_cast<snd_pcm_uframes_t>(buffer);
  if (err >= 0) err = snd_pcm_hw_params_set_period_size_near(pcm, hw, &p, nullptr);
  if (err >= 0) err = snd_pcm_hw_params_set_buffer_size_near(pcm, hw, &b);
  if (err >= 0) err = snd_pcm_hw_params(pcm, hw);
  if (err < 0) return err;
  snd_pcm_hw_params_get_period_size(hw, &p, nullptr);
  snd_pcm_hw_params_get_buffer_size(hw, &b);
  period = static_cast<int>(p);
  buffer = static_cast<int>(b);
  snd_pcm_sw_params_t* sw = nullptr;
  snd_pcm_sw_params_alloca(&sw);
  err = snd_pcm_sw_params_current(pcm, sw);
  if (err >= 0) err = snd_pcm_sw_params_set_avail_min(pcm, sw, p);
  if (err >= 0) err = snd_pcm_sw_params_set_start_threshold(pcm, sw, p);
  if (err >= 0) err = snd_pcm_sw_params(pcm, sw);
  if (err >= 0) err = snd_pcm_prepare(pcm);
  return err;
}

}  // namespace

std::unique_ptr<AudioDevice> open_audio_device(const std::string& name, int rate, int period,
                                               int periods, std::string& why) {
  silence_alsa_errors();
  snd_pcm_t* pcm = nullptr;
  int err = snd_pcm_open(&pcm, name.c_str(), SND_PCM_STREAM_PLAYBACK, SND_PCM_NONBLOCK);
  if (err < 0) {
    why = alsa_error(name, err);
    snd_config_update_free_global();
    return nullptr;
  }
  int buffer = period * periods;
  err = configure(pcm, rate, period, buffer);
  if (err < 0) {
    why = alsa_error(name, err) + " (48 kHz 16-bit stereo)";
    snd_pcm_close(pcm);
    snd_config_update_free_global();
    return nullptr;
  }
  const std::string description =
      "'" + name + "' (ALSA " + snd_pcm_type_name(snd_pcm_type(pcm)) + ")";
  return std::make_unique<AlsaDevice>(pcm, description, period, buffer);
}

namespace {

// The `file` plugin expands %c, %d, %s, %p and %% in its file name and treats a leading
// '|' as a command to pipe into: the temporary name never starts with '|', and '%' doubles.
std::string alsa_file_name(const std::string& path) {
  std::string s;
  for (char c : path) {
    s += c;
    if (c == '%') s += '%';
  }
  return s;
}

// Writes the frames through ALSA's file plugin (over null: faster than real time) to `tmp`.
// Returns an empty string, or what went wrong.
std::string alsa_write_wav(const std::string& tmp, std::span<const std::int16_t> frames, int rate) {
  silence_alsa_errors();
  snd_config_t* top = nullptr;
  snd_input_t* in = nullptr;
  const char* kConf = "pcm.pinball_wav { type file format wav slave { pcm { type null } } }";
  int err = snd_config_top(&top);
  if (err >= 0) err = snd_input_buffer_open(&in, kConf, -1);
  if (err >= 0) {
    err = snd_config_load(top, in);
    snd_input_close(in);
  }
  snd_config_t* node = nullptr;
  snd_config_t* file = nullptr;
  if (err >= 0) err = snd_config_search(top, "pcm.pinball_wav", &node);
  if (err >= 0) err = snd_config_imake_string(&file, "file", alsa_file_name(tmp).c_str());
  if (err >= 0) err = snd_config_add(node, file);
  snd_pcm_t* pcm = nullptr;
  if (err >= 0) err = snd_pcm_open_lconf(&pcm, "pinball_wav", SND_PCM_STREAM_PLAYBACK, 0, top);
  if (err >= 0) {
    err = snd_pcm_set_params(pcm, SND_PCM_FORMAT_S16_LE, SND_PCM_ACCESS_RW_INTERLEAVED, 2,
                             static_cast<unsigned>(rate), 0, 100000);
  }
  const std::size_t total = frames.size() / 2;
  std::size_t done = 0;
  while (err >= 0 && done < total) {
    const std::size_t n = std::min<std::size_t>(total - done, 4800);
    const snd_pcm_sframes_t w = snd_pcm_writei(pcm, frames.data() + 2 * done, n);
    if (w < 0) {
      err = static_cast<int>(w);
    } else {
      done += static_cast<std::size_t>(w);
    }
  }
  if (err >= 0) err = snd_pcm_drain(pcm);
  std::string why = err < 0 ? std::string("ALSA file plugin: ") + snd_strerror(err) : "";
  if (pcm) snd_pcm_close(pcm);  // the plugin completes the WAV header here
  if (top) snd_config_delete(top);
  snd_config_update_free_global();
  return why;
}

// The length of the "data" chunk of a WAV file, or -1.
long wav_data_bytes(const std::string& bytes) {
  if (bytes.size() < 12 || bytes.compare(0, 4, "RIFF") != 0 || bytes.compare(8, 4, "WAVE") != 0)
    return -1;
  std::size_t at = 12;
  while (at + 8 <= bytes.size()) {
    const auto u = [&](std::size_t i) {
      return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i]));
    };
    const std::uint32_t len = u(at + 4) | u(at + 5) << 8 | u(at + 6) << 16 | u(at + 7) << 24;
    if (bytes.compare(at, 4, "data") == 0) return static_cast<long>(len);
    at += 8 + len + (len & 1);
  }
  return -1;
}

}  // namespace

void write_wav_file(const std::string& path, std::span<const std::int16_t> frames, int rate) {
  static std::atomic<int> counter{0};
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path dir = fs::temp_directory_path(ec);
  if (ec) dir = "/tmp";
  const fs::path tmp = dir / ("pinball-wav-" + std::to_string(::getpid()) + "-" +
                              std::to_string(counter++) + ".wav");
  const std::string why = alsa_write_wav(tmp.string(), frames, rate);
  std::string bytes;
  {
    std::ifstream in(tmp, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  fs::remove(tmp, ec);
  if (!why.empty()) throw UserError(path + ": cannot write the WAV file: " + why);
  const long want = static_cast<long>(frames.size() * sizeof(std::int16_t));
  if (wav_data_bytes(bytes) != want) {
    throw UserError(path + ": cannot write the WAV file: ALSA's file plugin wrote " +
                    std::to_string(bytes.size()) + " bytes to " + tmp.string() + ", not a WAV of " +
                    std::to_string(want) + " data bytes");
  }
  write_file_atomic(path, bytes, "WAV file");
}

}  // namespace pinball::view
