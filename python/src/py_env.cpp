// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "py_env.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <iterator>
#include <limits>

#include "enum_names.hpp"
#include "pinball/core/check.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/physics/table_paths.hpp"

namespace pinball::python {

// The CLI's rule (src/physics/table_paths.cpp): the module finds the tables beside itself
// (the build tree links them there), in share/pinball/tables, or in the XDG data folders.
std::string resolve_table_path(const std::string& table) {
  return resolve_table(table);
}

std::shared_ptr<const TableSpec> load_shared_table(const std::string& table) {
  return std::make_shared<const TableSpec>(load_table(resolve_table_path(table)));
}

namespace {
constexpr auto kObsKinds = enum_names<ObsKind::kState>({"paper", "state"});
}  // namespace

const char* obs_kind_name(ObsKind kind) {
  return kObsKinds[kind];
}

ObsKind parse_obs_kind(const std::string& name) {
  return parse_name(kObsKinds, "observation", name);
}

// One bit per composite-state member (the rule in table.hpp, which the loader and Game
// enforce: a table that loaded has at most kMaxCompositeMembers).
ObsLayout obs_layout(const TableSpec& table, ObsKind kind) {
  ObsLayout l;
  l.kind = kind;
  l.composite_bits = composite_members(table);
  l.state_size = Environment::state_size(table);
  // The state vector's members' entries come after the fixed ones and one per rollover.
  l.state_members = state_index::kFixed + static_cast<int>(table.rollovers.size());
  l.other_balls = Environment::state_balls(table) - 1;
  return l;
}

std::vector<std::string> obs_names(const TableSpec& table, ObsKind kind) {
  if (kind == ObsKind::kState) return Environment::state_names(table);
  std::vector<std::string> n = {"x", "y", "vx", "vy", "in_region", "left_flipper", "right_flipper"};
  const ObsLayout l = obs_layout(table);
  for (int b = 0; b < l.composite_bits; ++b) n.push_back("composite_" + std::to_string(b));
  for (int b = 1; b <= l.other_balls; ++b) {
    const std::string ball = "ball" + std::to_string(b) + "_";
    for (const char* e : {"x", "y", "vx", "vy", "present"}) n.push_back(ball + e);
  }
  return n;
}

namespace {

// Environment::write_state, entry by entry (src/rl/environment.cpp):
//   x, y          2 p / size - 1. In play the ball's centre is at most a radius outside the
//                 table's rectangle (World::step ends the ball as escaped beyond that), and
//                 the last position of a ball is one tick's travel past the drain line or that
//                 edge: [-2, 2] holds that with half a table to spare (only an escaped ball, a
//                 guard that never fires, can be further out, or NaN).
//   vx, vy        v / 4: unbounded.
//   *_u, *_v      the ball in a flipper's rest frame in flipper lengths, clamped to [-4, 4].
//   *_angle       (angle - rest) / (up - rest), the flipper swept between the two: [0, 1].
//   ball_time     ball time / max_ball_time: the ball times out at the first tick at or past
//                 the limit, so up to one tick (and a float rounding) past 1.
//   flags         0/1, and fractions 0..1 (ball save left, multiplier - 1 of max - 1, tilt
//                 warnings of warnings + 1; the rules' progress: mode_*, mode_time, lock_lit,
//                 balls_locked, multiball, kickback_lit, extra_ball_lit): [0, 1].
//   ballK_*       a further ball (multiball): x, y as x, y; vx, vy unbounded; present 0/1.
// An entry not named here (a newer state vector than this module) is left unbounded.
bool ends_with(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

void state_bounds(const TableSpec& table, std::vector<double>& low, std::vector<double>& high) {
  const double inf = std::numeric_limits<double>::infinity();
  static const char* const kUnit[] = {
      "left_angle",   "right_angle", "left_pressed", "right_pressed", "in_region",     "at_launch",
      "ball_save",    "multiplier",  "extra_ball",   "tilted",        "tilt_warnings", "lock_lit",
      "balls_locked", "multiball",   "kickback_lit", "extra_ball_lit"};
  static const char* const kUnitPrefixes[] = {"skill_lane_", "member_", "drop_up_", "mode_"};
  const std::vector<std::string> names = Environment::state_names(table);
  low.assign(names.size(), -inf);
  high.assign(names.size(), inf);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    bool unit = std::find(std::begin(kUnit), std::end(kUnit), n) != std::end(kUnit);
    for (const char* prefix : kUnitPrefixes) unit = unit || n.rfind(prefix, 0) == 0;
    if (unit || ends_with(n, "_present")) {
      low[i] = 0;
      high[i] = 1;
    } else if (n == "x" || n == "y" || ends_with(n, "_x") || ends_with(n, "_y")) {
      low[i] = -2;
      high[i] = 2;
    } else if (n == "left_u" || n == "left_v" || n == "right_u" || n == "right_v") {
      low[i] = -4;
      high[i] = 4;
    } else if (n == "ball_time") {
      low[i] = 0;
      high[i] = 1 + 2 * table.time_step / table.max_ball_time;
    }
  }
}

}  // namespace

void obs_bounds(const TableSpec& table, ObsKind kind, std::vector<double>& low,
                std::vector<double>& high) {
  if (kind == ObsKind::kState) {
    state_bounds(table, low, high);
    return;
  }
  const double inf = std::numeric_limits<double>::infinity();
  low = {0, 0, -inf, -inf, 0};
  high = {table.width, table.height, inf, inf, 1};
  for (int side = 0; side < 2; ++side) {
    double lo = 0, hi = 0;
    if (side < static_cast<int>(table.flippers.size())) {
      const FlipperSpec& f = table.flippers[static_cast<std::size_t>(side)];
      lo = std::min(f.rest_angle, f.up_angle);
      hi = std::max(f.rest_angle, f.up_angle);
    }
    low.push_back(lo);
    high.push_back(hi);
  }
  const ObsLayout l = obs_layout(table);
  for (int b = 0; b < l.composite_bits; ++b) {
    low.push_back(0);
    high.push_back(1);
  }
  for (int b = 0; b < l.other_balls; ++b) {  // as the first ball's, and present 0/1
    low.insert(low.end(), {0, 0, -inf, -inf, 0});
    high.insert(high.end(), {table.width, table.height, inf, inf, 1});
  }
}

void write_obs(const ObsLayout& layout, const Observation& o, const World& world, double* out) {
  if (layout.kind == ObsKind::kState) {
    // Observation::state is always filled in a kState environment (SeededEnv asks for it).
    for (int i = 0; i < layout.state_size; ++i) {
      out[i] = static_cast<double>(o.state[static_cast<std::size_t>(i)]);
    }
    return;
  }
  out[0] = o.position.x();
  out[1] = o.position.y();
  out[2] = o.velocity.x();
  out[3] = o.velocity.y();
  out[kObsInRegion] = o.in_region ? 1.0 : 0.0;
  const int flippers = static_cast<int>(world.table().flippers.size());
  out[5] = flippers > 0 ? world.flipper_angle(0) : 0.0;
  out[6] = flippers > 1 ? world.flipper_angle(1) : 0.0;
  for (int b = 0; b < layout.composite_bits; ++b) {
    out[kObsFixed + b] = ((o.composite >> b) & 1u) ? 1.0 : 0.0;
  }
  if (layout.other_balls == 0) return;
  std::array<int, kMaxBalls> order{};
  const int n = world.has_ball() ? Environment::balls_by_urgency(world, order) : 0;
  double* slot = out + kObsFixed + layout.composite_bits;
  for (int s = 1; s <= layout.other_balls; ++s, slot += 5) {
    if (s >= n) {
      std::fill(slot, slot + 5, 0.0);
      continue;
    }
    const int i = order[static_cast<std::size_t>(s)];
    const Vec2& p = world.ball_position(i);
    const Vec2& v = world.ball_velocity(i);
    slot[0] = p.x();
    slot[1] = p.y();
    slot[2] = v.x();
    slot[3] = v.y();
    slot[4] = 1.0;
  }
}

Observation read_obs(const ObsLayout& layout, const TableSpec& table, const double* in) {
  Observation o;
  if (layout.kind == ObsKind::kState) {
    o.state.resize(static_cast<std::size_t>(layout.state_size));
    // Exact: every entry came from a float.
    for (int i = 0; i < layout.state_size; ++i) {
      o.state[static_cast<std::size_t>(i)] = static_cast<float>(in[i]);
    }
    namespace si = state_index;
    o.position = Vec2((in[si::kX] + 1) / 2 * table.width, (in[si::kY] + 1) / 2 * table.height);
    o.velocity = Vec2(in[si::kVx] * 4, in[si::kVy] * 4);
    o.in_region = in[si::kInRegion] != 0.0;
    o.launch = in[si::kAtLaunch] != 0.0;
    for (int b = 0; b < layout.composite_bits; ++b) {
      if (in[layout.state_members + b] != 0.0) o.composite |= 1u << b;
    }
    return o;
  }
  o.position = Vec2(in[0], in[1]);
  o.velocity = Vec2(in[2], in[3]);
  o.in_region = in[kObsInRegion] != 0.0;
  for (int b = 0; b < layout.composite_bits; ++b) {
    if (in[kObsFixed + b] != 0.0) o.composite |= 1u << b;
  }
  return o;
}

SeededEnv::SeededEnv(std::shared_ptr<const TableSpec> table, std::uint64_t seed, ActionSet actions,
                     ObsKind obs)
    : table_(std::move(table)),
      env_(*table_, actions, obs == ObsKind::kState),
      layout_(obs_layout(*table_, obs)) {
  rec_.base = seed;
}

void SeededEnv::seed(std::uint64_t base) {
  rec_.base = base;
  rec_.next_ball = 0;
}

const TimeStep& SeededEnv::reset() {
  rec_.ball = rec_.next_ball++;
  rec_.actions.clear();
  last_ = env_.reset(derive_seed(rec_.base, rec_.ball));
  rec_.started = true;
  pending_end_ = env_.done();
  return last_;
}

const TimeStep& SeededEnv::step(int action) {
  if (!rec_.started) throw ResetNeededError("step() before reset(): call reset() first");
  if (pending_end_) {
    // The ball ended before any decision: its one transition, the action ignored.
    pending_end_ = false;
    last_.reward = 0;
    last_.ticks = 0;
    rec_.actions.push_back(static_cast<std::uint8_t>(action));
    return last_;
  }
  try {
    last_ = env_.step(action);
  } catch (const StepAfterEnd&) {
    throw ResetNeededError("step() after the ball ended (terminated or truncated): call reset()");
  }
  rec_.actions.push_back(static_cast<std::uint8_t>(action));
  return last_;
}

void SeededEnv::replay(const Record& rec) {
  rec_.base = rec.base;
  if (rec.started) {
    rec_.next_ball = rec.ball;
    reset();
    for (std::uint8_t a : rec.actions) step(a);
  } else {
    rec_.started = false;
    pending_end_ = false;
    rec_.ball = rec.ball;
    rec_.actions.clear();
  }
  rec_.next_ball = rec.next_ball;
}

void SeededEnv::restore(const Environment::State& s) {
  env_.restore(s);
  last_.observation = env_.observation();
  last_.observation.game = nullptr;
}

BallEnd SeededEnv::ball_end() const {
  return env_.done() ? env_.game().last_ball_end() : BallEnd::kInPlay;
}

void SeededEnv::write_obs(double* out) const {
  python::write_obs(layout_, last_.observation, env_.game().world(), out);
}

BatchEnv::BatchEnv(std::shared_ptr<const TableSpec> table, const std::vector<std::uint64_t>& seeds,
                   int threads, ActionSet actions, ObsKind obs, Autoreset autoreset)
    : layout_(obs_layout(*table, obs)),
      autoreset_(autoreset),
      pool_(std::clamp(threads, 1, std::max(1, static_cast<int>(seeds.size())))) {
  if (seeds.empty()) throw UserError("a VectorEnv needs at least one environment");
  envs_.reserve(seeds.size());
  for (std::uint64_t s : seeds) {
    envs_.push_back(std::make_unique<SeededEnv>(table, s, actions, obs));
  }
}

void BatchEnv::reset(const std::vector<std::uint64_t>* seeds, const BatchOut& out,
                     const bool* mask) {
  if (seeds && seeds->size() != envs_.size()) {
    throw UserError("reset() needs one seed per environment: got " + std::to_string(seeds->size()) +
                    " for " + std::to_string(envs_.size()));
  }
  if (mask && !started_) {
    for (int i = 0; i < size(); ++i) {
      if (!mask[i]) {
        throw ResetNeededError("the first reset() must reset every env (env " + std::to_string(i) +
                               " is not in reset_mask)");
      }
    }
  }
  const std::size_t d = static_cast<std::size_t>(layout_.size());
  pool_.run(size(), [&](int i) {
    SeededEnv& e = *envs_[static_cast<std::size_t>(i)];
    const bool now = !mask || mask[i];
    double reward = 0;
    if (now) {
      if (seeds) e.seed((*seeds)[static_cast<std::size_t>(i)]);
      reward = e.reset().reward;
    }
    e.write_obs(out.obs + d * static_cast<std::size_t>(i));
    if (out.reward) out.reward[i] = reward;
    if (out.score) out.score[i] = e.score();
    if (out.ball_end) out.ball_end[i] = static_cast<std::int8_t>(e.ball_end());
    if (out.episode) out.episode[i] = static_cast<std::int64_t>(e.ball_index());
    if (out.launch) out.launch[i] = e.launch();
    if (out.was_reset) out.was_reset[i] = now;
    if (out.seed) out.seed[i] = e.ball_seed();
  });
  started_ = true;
}

void BatchEnv::step(const std::int64_t* actions, const BatchOut& out, const int* ids, int count) {
  if (!started_) throw ResetNeededError("step() before reset(): call reset() first");
  const int n = ids ? count : size();
  auto env_of = [&](int k) { return ids ? ids[k] : k; };
  if (autoreset_ == Autoreset::kDisabled) {
    for (int k = 0; k < n; ++k) {
      if (envs_[static_cast<std::size_t>(env_of(k))]->needs_reset()) {
        throw ResetNeededError("env " + std::to_string(env_of(k)) +
                               "'s ball ended and autoreset is disabled: reset it first, "
                               "reset(options={'reset_mask': mask})");
      }
    }
  }
  const std::size_t d = static_cast<std::size_t>(layout_.size());
  // Row i of `out` and actions[i] are those of env env_of(i).
  pool_.run(n, [&](int i) {
    SeededEnv& e = *envs_[static_cast<std::size_t>(env_of(i))];
    const std::size_t row = d * static_cast<std::size_t>(i);
    if (autoreset_ == Autoreset::kNextStep && e.needs_reset()) {
      // The ball ended in the previous step: this step starts the next one, the action ignored.
      const double reward = e.reset().reward;
      out.reward[i] = 0;
      out.terminated[i] = false;
      out.truncated[i] = false;
      out.ticks[i] = 0;
      out.ball_end[i] = static_cast<std::int8_t>(e.ball_end());
      out.score[i] = e.score();
      e.write_obs(out.final_obs + row);
      out.reset_reward[i] = reward;
      e.write_obs(out.obs + row);
      out.episode[i] = static_cast<std::int64_t>(e.ball_index());
      if (out.launch) out.launch[i] = e.launch();
      if (out.was_reset) out.was_reset[i] = true;
      return;
    }
    const TimeStep& ts = e.step(static_cast<int>(actions[i]));
    out.reward[i] = ts.reward;
    out.terminated[i] = ts.terminal;
    out.truncated[i] = ts.truncated;
    out.ticks[i] = ts.ticks;
    out.ball_end[i] = static_cast<std::int8_t>(e.ball_end());
    out.score[i] = e.score();
    e.write_obs(out.final_obs + row);
    out.reset_reward[i] = 0;
    const bool ended = ts.terminal || ts.truncated;
    if (ended && autoreset_ == Autoreset::kSameStep) out.reset_reward[i] = e.reset().reward;
    e.write_obs(out.obs + row);
    out.episode[i] = static_cast<std::int64_t>(e.ball_index());
    if (out.launch) out.launch[i] = e.launch();
    if (out.was_reset) out.was_reset[i] = ended && autoreset_ == Autoreset::kSameStep;
  });
}

int hardware_threads() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace pinball::python
