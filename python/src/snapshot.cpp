// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "snapshot.hpp"

#include <stdexcept>

#include "pinball/rl/binary_io.hpp"

namespace pinball::python {

namespace {

constexpr std::uint32_t kFormat = 1;
constexpr std::size_t kMaxItems = 1 << 20;

void put(BinaryWriter& w, const Vec2& v) {
  w.f64(v.x());
  w.f64(v.y());
}
Vec2 get_vec(BinaryReader& r) {
  const double x = r.f64();
  return Vec2(x, r.f64());
}
void put_bool(BinaryWriter& w, bool b) {
  w.u8(b ? 1 : 0);
}
bool get_bool(BinaryReader& r) {
  const std::uint8_t b = r.u8();
  if (b > 1) r.fail("bad bool");
  return b == 1;
}
void put_int(BinaryWriter& w, int v) {
  w.i64(v);
}
int get_int(BinaryReader& r) {
  return static_cast<int>(r.i64());
}
std::size_t get_count(BinaryReader& r) {
  const std::uint64_t n = r.u64();
  if (n > kMaxItems || n > r.remaining()) r.fail("bad length " + std::to_string(n));
  return static_cast<std::size_t>(n);
}
template <class T, class Put>
void put_all(BinaryWriter& w, const std::vector<T>& v, Put put_one) {
  w.u64(v.size());
  for (const T& x : v) put_one(x);
}
template <class T, class Get>
std::vector<T> get_all(BinaryReader& r, Get get_one) {
  std::vector<T> v(get_count(r));
  for (T& x : v) x = get_one();
  return v;
}
// Fields that newer States have and older ones do not (World::State::energy_supplied,
// Game::State::rolled_time): encoded when the State has them, so this file builds and round-
// trips with either. A field added later and not listed here makes encode_state() refuse.
#define PINBALL_OPTIONAL_F64(field)                                           \
  template <class S>                                                          \
  void put_##field(BinaryWriter& w, const S& s) {                             \
    if constexpr (requires { s.field; }) w.f64(static_cast<double>(s.field)); \
  }                                                                           \
  template <class S>                                                          \
  void get_##field(BinaryReader& r, S& s) {                                   \
    if constexpr (requires { s.field; }) s.field = r.f64();                   \
  }
PINBALL_OPTIONAL_F64(energy_supplied)
PINBALL_OPTIONAL_F64(rolled_time)
#undef PINBALL_OPTIONAL_F64

BallEnd get_end(BinaryReader& r) {
  const std::uint8_t e = r.u8();
  if (e > static_cast<std::uint8_t>(BallEnd::kEscaped)) r.fail("bad ball end");
  return static_cast<BallEnd>(e);
}

void put_world(BinaryWriter& w, const World::State& s) {
  for (std::uint64_t x : s.rng.state()) w.u64(x);
  put_bool(w, s.has_ball);
  w.u8(static_cast<std::uint8_t>(s.end));
  put(w, s.p);
  put(w, s.v);
  w.f64(s.ball_time);
  put(w, s.stuck_anchor);
  w.f64(s.stuck_since);
  for (bool b : s.up) put_bool(w, b);
  for (double a : s.angle) w.f64(a);
  w.f64(s.time_limit);
  put_all(w, s.drop_up, [&](std::uint8_t x) { w.u8(x); });
  put_all(w, s.sensor_inside, [&](std::uint8_t x) { w.u8(x); });
  put(w, s.last_noted);
  put_all(w, s.contacts, [&](const Contact& c) {
    put_int(w, c.body);
    w.f64(c.normal_speed);
    put(w, c.point);
  });
  put_all(w, s.rollovers_hit, [&](int x) { put_int(w, x); });
  w.u64(s.steps);
  w.u64(s.capped_steps);
  w.u64(s.energy_inputs);
  put_energy_supplied(w, s);
}

World::State get_world(BinaryReader& r) {
  World::State s;
  Rng::State rng{};
  for (std::uint64_t& x : rng) x = r.u64();
  s.rng.set_state(rng);
  s.has_ball = get_bool(r);
  s.end = get_end(r);
  s.p = get_vec(r);
  s.v = get_vec(r);
  s.ball_time = r.f64();
  s.stuck_anchor = get_vec(r);
  s.stuck_since = r.f64();
  for (bool& b : s.up) b = get_bool(r);
  for (double& a : s.angle) a = r.f64();
  s.time_limit = r.f64();
  s.drop_up = get_all<std::uint8_t>(r, [&] { return r.u8(); });
  s.sensor_inside = get_all<std::uint8_t>(r, [&] { return r.u8(); });
  s.last_noted = get_vec(r);
  s.contacts = get_all<Contact>(r, [&] {
    Contact c;
    c.body = get_int(r);
    c.normal_speed = r.f64();
    c.point = get_vec(r);
    return c;
  });
  s.rollovers_hit = get_all<int>(r, [&] { return get_int(r); });
  s.steps = r.u64();
  s.capped_steps = r.u64();
  s.energy_inputs = r.u64();
  get_energy_supplied(r, s);
  return s;
}

void put_game(BinaryWriter& w, const Game::State& s) {
  put_world(w, s.world);
  put_int(w, s.ball);
  put_bool(w, s.over);
  w.u8(static_cast<std::uint8_t>(s.last_end));
  w.i64(s.score);
  w.i64(s.ball_score);
  put_all(w, s.ball_scores, [&](std::int64_t x) { w.i64(x); });
  put_all(w, s.progress, [&](std::uint32_t x) { w.u32(x); });
  put_all(w, s.bank_pending, [&](std::uint8_t x) { w.u8(x); });
  put_bool(w, s.any_bank_pending);
  put_all(w, s.lamps, [&](std::uint8_t x) { w.u8(x); });
  w.u64(s.ticks);
  w.i64(s.bonus);
  put_int(w, s.multiplier);
  put_bool(w, s.saved);
  put_int(w, s.skill_lane);
  put_bool(w, s.skill_open);
  put_int(w, s.warnings);
  put_bool(w, s.tilted);
  w.f64(s.last_nudge);
  put_int(w, s.extra_earned);
  put_int(w, s.extra_pending);
  put_rolled_time(w, s);
}

Game::State get_game(BinaryReader& r) {
  Game::State s;
  s.world = get_world(r);
  s.ball = get_int(r);
  s.over = get_bool(r);
  s.last_end = get_end(r);
  s.score = r.i64();
  s.ball_score = r.i64();
  s.ball_scores = get_all<std::int64_t>(r, [&] { return r.i64(); });
  s.progress = get_all<std::uint32_t>(r, [&] { return r.u32(); });
  s.bank_pending = get_all<std::uint8_t>(r, [&] { return r.u8(); });
  s.any_bank_pending = get_bool(r);
  s.lamps = get_all<std::uint8_t>(r, [&] { return r.u8(); });
  s.ticks = r.u64();
  s.bonus = r.i64();
  s.multiplier = get_int(r);
  s.saved = get_bool(r);
  s.skill_lane = get_int(r);
  s.skill_open = get_bool(r);
  s.warnings = get_int(r);
  s.tilted = get_bool(r);
  s.last_nudge = r.f64();
  s.extra_earned = get_int(r);
  s.extra_pending = get_int(r);
  get_rolled_time(r, s);
  return s;
}

}  // namespace

std::string encode_state(const Environment::State& s) {
  BinaryWriter w;
  w.u32(kFormat);
  put_game(w, s.game);
  put(w, s.position);
  put(w, s.velocity);
  w.u32(s.composite);
  put_bool(w, s.in_region);
  put_bool(w, s.launch);
  put_bool(w, s.done);
  w.u64(s.total_ticks);
  if (!(decode_state(w.bytes()) == s)) {
    throw std::logic_error(
        "pickle: Environment::State has a field python/src/snapshot.cpp does not encode "
        "(a bug: please report)");
  }
  return w.bytes();
}

Environment::State decode_state(const std::string& bytes) {
  BinaryReader r(bytes, "pickled pinball env");
  if (r.u32() != kFormat) r.fail("unknown snapshot format");
  Environment::State s;
  s.game = get_game(r);
  s.position = get_vec(r);
  s.velocity = get_vec(r);
  s.composite = r.u32();
  s.in_region = get_bool(r);
  s.launch = get_bool(r);
  s.done = get_bool(r);
  s.total_ticks = r.u64();
  if (r.remaining() != 0) r.fail("trailing bytes");
  return s;
}

}  // namespace pinball::python
