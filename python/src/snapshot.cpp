// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "snapshot.hpp"

#include <array>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "pinball/rl/binary_io.hpp"

namespace pinball::python {

namespace {

// 2 since 2026-12-25: multiball, saucers and the progress rules (issue 29); 3 since the same
// day: the ramps' and orbits' state (Game::State::ramp_from ...), which format 2 lacks (read
// back as none passed and none made).
constexpr std::uint32_t kFormat = 3;
constexpr std::uint32_t kOldestFormat = 2;
constexpr std::size_t kMaxItems = 1 << 20;

// The fields of each State, in the order of the bytes: one list, which Writer and Reader both
// walk (io(field, ...) writes each field or reads it back). Fields that newer States have and
// older ones do not (World::State::energy_supplied, Game::State::rolled_time) are in the
// bytes when the State has them, so this file builds and round-trips with either. A field
// added later and not listed here makes encode_state() refuse.
template <class IO, class S>
requires std::is_same_v<std::remove_const_t<S>, Contact>
void fields(IO& io, S& c) {
  io(c.body, c.normal_speed, c.point);
}

template <class IO, class S>
requires std::is_same_v<std::remove_const_t<S>, World::Ball>
void fields(IO& io, S& b) {
  io(b.p, b.v, b.stuck_anchor, b.stuck_since, b.sensor_inside, b.last_noted, b.held, b.leaving);
}

template <class IO, class S>
requires std::is_same_v<std::remove_const_t<S>, World::State>
void fields(IO& io, S& s) {
  io(s.rng, s.has_ball, s.end, s.p, s.v, s.ball_time, s.stuck_anchor, s.stuck_since, s.up, s.angle,
     s.time_limit, s.drop_up, s.sensor_inside, s.last_noted, s.contacts, s.rollovers_hit, s.steps,
     s.capped_steps, s.energy_inputs);
  if constexpr (requires { s.energy_supplied; }) io(s.energy_supplied);
  io(s.held, s.leaving, s.others, s.saucers_hit, s.ball_hits, s.lost);
}

template <class IO, class S>
requires std::is_same_v<std::remove_const_t<S>, Game::State>
void fields(IO& io, S& s) {
  io(s.world, s.ball, s.over, s.last_end, s.score, s.ball_score, s.ball_scores, s.progress,
     s.bank_pending, s.any_bank_pending, s.lamps, s.ticks, s.bonus, s.multiplier, s.saved,
     s.skill_lane, s.skill_open, s.warnings, s.tilted, s.last_nudge, s.extra_earned,
     s.extra_pending);
  if constexpr (requires { s.rolled_time; }) io(s.rolled_time);
  io(s.mode, s.mode_hits, s.mode_until, s.next_mode, s.modes_completed, s.modes_done, s.extra_lit,
     s.lock_lit, s.locked, s.multiball, s.multiball_save_until, s.feed, s.jackpots, s.kickback_lit,
     s.replays, s.match, s.eject_at);
  if (io.format >= 3) io(s.ramp_from, s.orbit_from, s.orbit_end, s.ramps_made, s.orbits_made);
}

template <class IO, class S>
requires std::is_same_v<std::remove_const_t<S>, Environment::State>
void fields(IO& io, S& s) {
  io(s.game, s.position, s.velocity, s.composite, s.in_region, s.launch, s.done, s.total_ticks);
}

template <class T>
struct IsArray : std::false_type {};
template <class T, std::size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};
template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};

// How each type of field is written: bool and the enums as u8, int as i64, a Vec2 as two
// f64, an Rng as its state; an array item by item, a vector as its length and its items.
struct Writer {
  BinaryWriter& w;
  std::uint32_t format = kFormat;

  template <class... T>
  void operator()(const T&... x) {
    (one(x), ...);
  }

  template <class T>
  void one(const T& x) {
    if constexpr (std::is_same_v<T, bool>) {
      w.u8(x ? 1 : 0);
    } else if constexpr (std::is_same_v<T, BallEnd> || std::is_same_v<T, std::uint8_t>) {
      w.u8(static_cast<std::uint8_t>(x));
    } else if constexpr (std::is_same_v<T, std::uint32_t>) {
      w.u32(x);
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      w.u64(x);
    } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>) {
      w.i64(x);
    } else if constexpr (std::is_same_v<T, double>) {
      w.f64(x);
    } else if constexpr (std::is_same_v<T, Vec2>) {
      w.f64(x.x());
      w.f64(x.y());
    } else if constexpr (std::is_same_v<T, Rng>) {
      for (std::uint64_t v : x.state()) w.u64(v);
    } else if constexpr (IsArray<T>::value) {
      for (const auto& item : x) one(item);
    } else if constexpr (IsVector<T>::value) {
      w.u64(x.size());
      for (const auto& item : x) one(item);
    } else {
      fields(*this, x);
    }
  }
};

// The same, read back, each value checked as far as its type allows (a bool is 0 or 1, a ball
// end one of BallEnd's, a length at most kMaxItems and the bytes left).
struct Reader {
  BinaryReader& r;
  std::uint32_t format = kFormat;  // of the bytes read

  template <class... T>
  void operator()(T&... x) {
    (one(x), ...);
  }

  template <class T>
  void one(T& x) {
    if constexpr (std::is_same_v<T, bool>) {
      const std::uint8_t b = r.u8();
      if (b > 1) r.fail("bad bool");
      x = b == 1;
    } else if constexpr (std::is_same_v<T, BallEnd>) {
      const std::uint8_t e = r.u8();
      if (e > static_cast<std::uint8_t>(BallEnd::kEscaped)) r.fail("bad ball end");
      x = static_cast<BallEnd>(e);
    } else if constexpr (std::is_same_v<T, std::uint8_t>) {
      x = r.u8();
    } else if constexpr (std::is_same_v<T, std::uint32_t>) {
      x = r.u32();
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      x = r.u64();
    } else if constexpr (std::is_same_v<T, int>) {
      x = static_cast<int>(r.i64());
    } else if constexpr (std::is_same_v<T, std::int64_t>) {
      x = r.i64();
    } else if constexpr (std::is_same_v<T, double>) {
      x = r.f64();
    } else if constexpr (std::is_same_v<T, Vec2>) {
      const double vx = r.f64();
      x = Vec2(vx, r.f64());
    } else if constexpr (std::is_same_v<T, Rng>) {
      Rng::State state{};
      for (std::uint64_t& v : state) v = r.u64();
      x.set_state(state);
    } else if constexpr (IsArray<T>::value) {
      for (auto& item : x) one(item);
    } else if constexpr (IsVector<T>::value) {
      const std::uint64_t n = r.u64();
      if (n > kMaxItems || n > r.remaining()) r.fail("bad length " + std::to_string(n));
      x = T(static_cast<std::size_t>(n));
      for (auto& item : x) one(item);
    } else {
      fields(*this, x);
    }
  }
};

}  // namespace

std::string encode_state(const Environment::State& s) {
  BinaryWriter w;
  w.u32(kFormat);
  Writer{w, kFormat}(s);
  if (!(decode_state(w.bytes()) == s)) {
    throw std::logic_error(
        "pickle: Environment::State has a field python/src/snapshot.cpp does not encode "
        "(a bug: please report)");
  }
  return w.bytes();
}

Environment::State decode_state(const std::string& bytes) {
  BinaryReader r(bytes, "pickled pinball env");
  const std::uint32_t format = r.u32();
  if (format < kOldestFormat || format > kFormat) r.fail("unknown snapshot format");
  Environment::State s;
  Reader{r, format}(s);
  if (r.remaining() != 0) r.fail("trailing bytes");
  return s;
}

}  // namespace pinball::python
