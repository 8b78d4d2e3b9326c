#include "py_env.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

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

// One bit per composite-state member (the rule in table.hpp, which the loader and Game
// enforce: a table that loaded has at most kMaxCompositeMembers).
ObsLayout obs_layout(const TableSpec& table) {
  ObsLayout l;
  l.composite_bits = composite_members(table);
  return l;
}

std::vector<std::string> obs_names(const TableSpec& table) {
  std::vector<std::string> n = {"x", "y", "vx", "vy", "in_region", "left_flipper", "right_flipper"};
  const ObsLayout l = obs_layout(table);
  for (int b = 0; b < l.composite_bits; ++b) n.push_back("composite_" + std::to_string(b));
  return n;
}

void obs_bounds(const TableSpec& table, std::vector<double>& low, std::vector<double>& high) {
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
}

void write_obs(const ObsLayout& layout, const Observation& o, const World& world, double* out) {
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
}

Observation read_obs(const ObsLayout& layout, const double* in) {
  Observation o;
  o.position = Vec2(in[0], in[1]);
  o.velocity = Vec2(in[2], in[3]);
  o.in_region = in[kObsInRegion] != 0.0;
  for (int b = 0; b < layout.composite_bits; ++b) {
    if (in[kObsFixed + b] != 0.0) o.composite |= 1u << b;
  }
  return o;
}

SeededEnv::SeededEnv(std::shared_ptr<const TableSpec> table, std::uint64_t seed)
    : table_(std::move(table)), env_(*table_), layout_(obs_layout(*table_)), base_(seed) {}

void SeededEnv::seed(std::uint64_t base) {
  base_ = base;
  next_ball_ = 0;
}

const TimeStep& SeededEnv::reset() {
  ball_ = next_ball_++;
  last_ = env_.reset(derive_seed(base_, ball_));
  started_ = true;
  pending_end_ = env_.done();
  return last_;
}

const TimeStep& SeededEnv::step(int action) {
  if (!started_) throw ResetNeededError("step() before reset(): call reset() first");
  if (pending_end_) {
    // The ball ended before any decision: its one transition, the action ignored.
    pending_end_ = false;
    last_.reward = 0;
    last_.ticks = 0;
    return last_;
  }
  if (env_.done()) {
    throw ResetNeededError("step() after the ball ended (terminated or truncated): call reset()");
  }
  last_ = env_.step(action);
  return last_;
}

BallEnd SeededEnv::ball_end() const {
  return env_.done() ? env_.game().last_ball_end() : BallEnd::kInPlay;
}

void SeededEnv::write_obs(double* out) const {
  python::write_obs(layout_, last_.observation, env_.game().world(), out);
}

BatchEnv::BatchEnv(std::shared_ptr<const TableSpec> table, const std::vector<std::uint64_t>& seeds,
                   int threads)
    : layout_(obs_layout(*table)),
      pool_(std::clamp(threads, 1, std::max(1, static_cast<int>(seeds.size())))) {
  if (seeds.empty()) throw UserError("a VectorEnv needs at least one environment");
  envs_.reserve(seeds.size());
  for (std::uint64_t s : seeds) envs_.push_back(std::make_unique<SeededEnv>(table, s));
}

void BatchEnv::reset(const std::vector<std::uint64_t>* seeds, const BatchOut& out) {
  if (seeds && seeds->size() != envs_.size()) {
    throw UserError("reset() needs one seed per environment: got " + std::to_string(seeds->size()) +
                    " for " + std::to_string(envs_.size()));
  }
  const std::size_t d = static_cast<std::size_t>(layout_.size());
  pool_.run(size(), [&](int i) {
    SeededEnv& e = *envs_[static_cast<std::size_t>(i)];
    if (seeds) e.seed((*seeds)[static_cast<std::size_t>(i)]);
    const TimeStep& ts = e.reset();
    e.write_obs(out.obs + d * static_cast<std::size_t>(i));
    if (out.reward) out.reward[i] = ts.reward;
    if (out.score) out.score[i] = e.score();
    if (out.ball_end) out.ball_end[i] = static_cast<std::int8_t>(e.ball_end());
    if (out.episode) out.episode[i] = static_cast<std::int64_t>(e.ball_index());
  });
  started_ = true;
}

void BatchEnv::step(const std::int64_t* actions, const BatchOut& out) {
  if (!started_) throw ResetNeededError("step() before reset(): call reset() first");
  const std::size_t d = static_cast<std::size_t>(layout_.size());
  pool_.run(size(), [&](int i) {
    SeededEnv& e = *envs_[static_cast<std::size_t>(i)];
    const std::size_t row = d * static_cast<std::size_t>(i);
    const TimeStep& ts = e.step(static_cast<int>(actions[i]));
    out.reward[i] = ts.reward;
    out.terminated[i] = ts.terminal;
    out.truncated[i] = ts.truncated;
    out.ticks[i] = ts.ticks;
    out.ball_end[i] = static_cast<std::int8_t>(e.ball_end());
    out.score[i] = e.score();
    e.write_obs(out.final_obs + row);
    out.reset_reward[i] = 0;
    if (ts.terminal || ts.truncated) out.reset_reward[i] = e.reset().reward;
    e.write_obs(out.obs + row);
    out.episode[i] = static_cast<std::int64_t>(e.ball_index());
  });
}

int hardware_threads() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace pinball::python
