// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// pinball._core: the pybind11 bindings of the environment API (py_env.hpp), render() and
// the agents. The Python package (python/pinball/__init__.py) adds the spaces, make(),
// Gymnasium registration and docstrings for users; docs/python.md is the manual.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "enum_names.hpp"
#include "frame.hpp"
#include "pinball/core/check.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/physics/table_paths.hpp"
#include "pinball/rl/agent_file.hpp"
#include "pinball/rl/dqn.hpp"
#include "pinball/rl/evaluate.hpp"
#include "py_env.hpp"
#include "snapshot.hpp"

namespace py = pybind11;

namespace pinball::python {

namespace {

using F64Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using F32Array = py::array_t<float, py::array::c_style | py::array::forcecast>;

std::string type_name(const py::handle& h) {
  return Py_TYPE(h.ptr())->tp_name;
}

std::uint64_t random_seed() {
  std::random_device rd;
  return (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
}

// A Python or numpy integer (not bool) in [0, 2**64 - 1]; `expected` says what was wanted in
// the type error.
std::uint64_t to_u64(const py::handle& h, const char* what, const char* expected) {
  if (py::isinstance<py::bool_>(h) || !PyIndex_Check(h.ptr())) {
    throw py::type_error(std::string(what) + " must be " + expected + ", not " + type_name(h));
  }
  const py::object v = py::reinterpret_steal<py::object>(PyNumber_Index(h.ptr()));
  if (!v) throw py::error_already_set();
  const unsigned long long x = PyLong_AsUnsignedLongLong(v.ptr());
  if (x == static_cast<unsigned long long>(-1) && PyErr_Occurred()) {
    PyErr_Clear();
    throw py::value_error(std::string(what) + " must be in [0, 2**64 - 1], got " +
                          py::str(v).cast<std::string>());
  }
  return x;
}

// An int in [0, 2**64 - 1], or None: a fresh random seed from the operating system.
std::uint64_t to_seed(const py::handle& h, const char* what) {
  if (h.is_none()) return random_seed();
  return to_u64(h, what, "an int in [0, 2**64 - 1] or None");
}

// What the actions of `set` are, for messages: "0 (wait) or 1 (flip)", "in 0..N-1 (the player
// action set)". Unknown `actions=` / `observation=` strings are parse_action_set's and
// parse_obs_kind's UserError (a ValueError in Python), naming the known ones.
std::string action_range(ActionSet set) {
  if (set == ActionSet::kPaper) return "0 (wait) or 1 (flip)";
  return "in 0.." + std::to_string(action_count(set) - 1) + " (the " + action_set_name(set) +
         " action set)";
}

// After a bad value, for the paper's set: which set that is, and that there is another.
std::string action_set_note(ActionSet set) {
  if (set != ActionSet::kPaper) return "";
  return " (the paper action set; actions='player' has " + std::to_string(kPlayerActions) + ")";
}

// One action: an int (or numpy integer) in the action set (paper: 0 = wait or 1 = flip).
int to_action(const py::handle& h, ActionSet set) {
  if (!PyIndex_Check(h.ptr())) {
    throw py::type_error(std::string("action must be an int") +
                         (set == ActionSet::kPaper ? ", " : " ") + action_range(set) + ", not " +
                         type_name(h));
  }
  const py::object v = py::reinterpret_steal<py::object>(PyNumber_Index(h.ptr()));
  if (!v) throw py::error_already_set();
  int overflow = 0;
  const long long a = PyLong_AsLongLongAndOverflow(v.ptr(), &overflow);
  if (overflow != 0 || a < 0 || a >= action_count(set)) {
    throw py::value_error("action must be " + action_range(set) + ", got " +
                          py::str(v).cast<std::string>() + action_set_note(set));
  }
  return static_cast<int>(a);
}

// n actions: a 1-D array-like of integers (or bools), each in the action set.
std::vector<std::int64_t> to_actions(const py::handle& h, int n, ActionSet set) {
  const py::array a = py::array::ensure(h);
  if (!a) {
    PyErr_Clear();
    throw py::type_error("actions must be a 1-D array of " + std::to_string(n) + " ints, not " +
                         type_name(h));
  }
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u' && kind != 'b') {
    throw py::type_error("actions must be integers " + action_range(set) + ", got dtype " +
                         py::str(a.dtype()).cast<std::string>());
  }
  if (a.ndim() != 1 || a.shape(0) != n) {
    std::string shape;
    for (py::ssize_t i = 0; i < a.ndim(); ++i)
      shape += (i ? ", " : "") + std::to_string(a.shape(i));
    throw py::value_error("actions must have shape (" + std::to_string(n) + ",), got (" + shape +
                          ")");
  }
  // Unsigned values past int64's range would wrap in the cast below: refuse them first.
  if (kind == 'u' && a.itemsize() == 8) {
    const auto big = py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>(a);
    for (int i = 0; i < n; ++i) {
      if (big.data()[i] > static_cast<std::uint64_t>(action_count(set) - 1)) {
        throw py::value_error("actions[" + std::to_string(i) + "] must be " + action_range(set) +
                              ", got " + std::to_string(big.data()[i]) + action_set_note(set));
      }
    }
  }
  const auto ints = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>(a);
  std::vector<std::int64_t> out(ints.data(), ints.data() + n);
  for (int i = 0; i < n; ++i) {
    const std::int64_t v = out[static_cast<std::size_t>(i)];
    if (v < 0 || v >= action_count(set)) {
      throw py::value_error("actions[" + std::to_string(i) + "] must be " + action_range(set) +
                            ", got " + std::to_string(v) + action_set_note(set));
    }
  }
  return out;
}

// The names of the actions at a decision in the control region, or at a launch decision.
py::tuple action_names_of(ActionSet set, bool launch) {
  py::list l;
  for (int a = 0; a < action_count(set); ++a) l.append(action_name(set, a, launch));
  return py::tuple(l);
}

// Marks an object busy while its GIL-free work runs, so that a second Python thread calling
// into it meanwhile gets an error instead of a data race. Made and destroyed with the GIL held.
class BusyGuard {
 public:
  BusyGuard(bool& busy, const char* what) : busy_(busy) {
    if (busy_) throw std::runtime_error(std::string(what) + " is busy on another thread");
    busy_ = true;
  }
  ~BusyGuard() { busy_ = false; }
  BusyGuard(const BusyGuard&) = delete;
  BusyGuard& operator=(const BusyGuard&) = delete;

 private:
  bool& busy_;
};

py::object ball_end_name(BallEnd e) {
  if (e == BallEnd::kInPlay) return py::none();
  return py::str(to_string(e));
}

F64Array bounds_array(const TableSpec& table, ObsKind kind, bool high) {
  std::vector<double> lo, hi;
  obs_bounds(table, kind, lo, hi);
  const std::vector<double>& v = high ? hi : lo;
  F64Array a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// A ball's own seed as numpy.uint64: every seed fits (a Python int past 2**63 - 1 would not fit
// the int64 arrays that Gymnasium's vector envs stack info values into).
py::object uint64_scalar(std::uint64_t v) {
  return py::module_::import("numpy").attr("uint64")(py::int_(v));
}

// A non-negative int (Python or numpy integer; not bool), for ball indices.
std::uint64_t to_index(const py::handle& h, const char* what) {
  return to_u64(h, what, "an int >= 0");
}

// What an Env and a VectorEnv are made with, and show alike (their Python base class
// _EnvSpaces, bind_env_spaces): the table, the action set and the observation layout.
class EnvSpaces {
 public:
  EnvSpaces(ActionSet actions, ObsKind obs, std::shared_ptr<const TableSpec> table)
      : actions_(actions), obs_kind_(obs), table_(std::move(table)) {}
  const TableSpec& table() const { return *table_; }
  ActionSet action_set() const { return actions_; }
  ObsKind obs_kind() const { return obs_kind_; }

 protected:
  ActionSet actions_;
  ObsKind obs_kind_;
  std::shared_ptr<const TableSpec> table_;
};

// One environment (pinball.make wraps it).
class PyEnv : public EnvSpaces {
 public:
  PyEnv(const std::string& table, const py::object& seed, int render_width, int render_height,
        const std::string& actions, const std::string& observation, bool hud)
      : PyEnv(load_shared_table(table), to_seed(seed, "seed"), render_width, render_height,
              parse_action_set(actions), parse_obs_kind(observation), hud) {}

  // `hud` false: render() draws the table alone (no HUD, key hints or prompts).
  PyEnv(std::shared_ptr<const TableSpec> table, std::uint64_t seed, int render_width,
        int render_height, ActionSet actions, ObsKind obs, bool hud)
      : EnvSpaces(actions, obs, std::move(table)),
        env_(table_, seed, actions_, obs_kind_),
        render_w_(render_width),
        render_h_(render_height),
        hud_(hud) {
    if (render_h_ < 1 || render_w_ < 0) {
      throw py::value_error("render_height must be >= 1 and render_width >= 0 (0: natural)");
    }
  }

  // `ball`: None, or j: the ball to play is ball j (of `seed` if given, else of the base seed).
  py::tuple reset(const py::object& seed, const py::object& ball) {
    const bool reseed = !seed.is_none();
    const std::uint64_t s = reseed ? to_seed(seed, "seed") : 0;
    const std::uint64_t j = ball.is_none() ? 0 : to_index(ball, "options['ball']");
    if (reseed) env_.seed(s);
    if (!ball.is_none()) env_.set_next_ball(j);
    const TimeStep& ts = env_.reset();
    py::dict info = step_info(ts);
    info["reward"] = ts.reward;
    info["ball"] = env_.ball_index();
    info["seed"] = uint64_scalar(env_.ball_seed());
    if (actions_ != ActionSet::kPaper) info["launch"] = env_.launch();
    return py::make_tuple(obs(), info);
  }

  py::tuple step(const py::handle& action) {
    const TimeStep& ts = env_.step(to_action(action, actions_));
    return py::make_tuple(obs(), ts.reward, ts.terminal, ts.truncated, step_info(ts));
  }

  py::array render() {
    if (!frame_) frame_ = std::make_unique<FrameRenderer>(*table_, render_w_, render_h_, hud_);
    py::array_t<std::uint8_t> img({frame_->height(), frame_->width(), 3});
    frame_->draw(env_.env().game(), img.mutable_data());
    return img;
  }

  py::list legal_actions() const {
    py::list l;
    if (!env_.needs_reset()) {
      for (int a = 0; a < action_count(actions_); ++a) l.append(a);
    }
    return l;
  }

  void close() { frame_.reset(); }
  const SeededEnv& env() const { return env_; }
  bool hud() const { return hud_; }

  // deepcopy: the same table (shared: a TableSpec never changes), this env's ball replayed and
  // its snapshot restored, so the copy goes on bit for bit as this env would.
  std::unique_ptr<PyEnv> copy() const {
    auto c = std::make_unique<PyEnv>(table_, env_.base_seed(), render_w_, render_h_, actions_,
                                     obs_kind_, hud_);
    const SeededEnv::Record r = env_.record();
    c->env_.replay(r);
    if (r.started) c->restore_checked(env_.snapshot(), "deepcopy");
    return c;
  }

  // pickle: what the env was made with (the table by file and by name, with its fingerprint),
  // its SeededEnv::Record and its snapshot (Environment::State, snapshot.hpp).
  py::dict getstate() const {
    const SeededEnv::Record r = env_.record();
    py::dict d;
    d["format"] = 1;
    d["table_path"] = table_->source_path;
    d["table_name"] = table_->name;
    d["fingerprint"] = table_->fingerprint();
    d["actions"] = action_set_name(actions_);
    d["observation"] = obs_kind_name(obs_kind_);
    d["render_width"] = render_w_;
    d["render_height"] = render_h_;
    d["hud"] = hud_;
    d["base"] = r.base;
    d["ball"] = r.ball;
    d["next_ball"] = r.next_ball;
    d["started"] = r.started;
    d["actions_played"] =
        py::bytes(reinterpret_cast<const char*>(r.actions.data()), r.actions.size());
    d["snapshot"] = r.started ? py::bytes(encode_state(env_.snapshot())) : py::bytes();
    return d;
  }

  static std::unique_ptr<PyEnv> from_state(const py::dict& d) {
    if (!d.contains("format") || d["format"].cast<int>() != 1) {
      throw UserError("not a pickled pinball env of this version (format 1)");
    }
    const auto path = d["table_path"].cast<std::string>();
    const auto name = d["table_name"].cast<std::string>();
    const auto fingerprint = d["fingerprint"].cast<std::uint64_t>();
    // The file it was made from if it is still there and the same; else the shipped table of
    // that name (another machine, another install), if it is the same table.
    std::shared_ptr<const TableSpec> table;
    std::error_code ec;
    if (std::filesystem::is_regular_file(path, ec)) {
      auto t = load_shared_table(path);
      if (t->fingerprint() == fingerprint) table = std::move(t);
    }
    if (!table) {
      std::shared_ptr<const TableSpec> t;
      try {
        t = load_shared_table(name);
      } catch (const UserError&) {
      }
      if (!t || t->fingerprint() != fingerprint) {
        throw UserError("cannot unpickle this env: neither " + path + " nor a shipped table '" +
                        name + "' is the table it was pickled with (its fingerprint differs)");
      }
      table = std::move(t);
    }
    auto e = std::make_unique<PyEnv>(table, d["base"].cast<std::uint64_t>(),
                                     d["render_width"].cast<int>(), d["render_height"].cast<int>(),
                                     parse_action_set(d["actions"].cast<std::string>()),
                                     parse_obs_kind(d["observation"].cast<std::string>()),
                                     // pickles made before the option: with the HUD
                                     !d.contains("hud") || d["hud"].cast<bool>());
    SeededEnv::Record r;
    r.base = d["base"].cast<std::uint64_t>();
    r.ball = d["ball"].cast<std::uint64_t>();
    r.next_ball = d["next_ball"].cast<std::uint64_t>();
    r.started = d["started"].cast<bool>();
    const std::string played = d["actions_played"].cast<std::string>();
    r.actions.assign(played.begin(), played.end());
    for (std::uint8_t a : r.actions) {
      if (a >= action_count(e->actions_)) throw UserError("a pickled env with a bad action");
    }
    e->env_.replay(r);
    if (r.started) {
      e->restore_checked(decode_state(d["snapshot"].cast<std::string>()), "unpickle");
    }
    return e;
  }

 private:
  // Restores `s` over the replayed ball, first checking that the replay reached the same
  // place: what decides the rest of the ball (what World::state_hash covers: the ball, the
  // flippers, the ball clock, the RNG, the drop targets) and the ball's score.
  void restore_checked(const Environment::State& s, const char* what) {
    const Environment::State now = env_.snapshot();
    const World::State &a = now.game.world, &b = s.game.world;
    if (a.rng != b.rng || a.has_ball != b.has_ball || a.end != b.end || a.p != b.p || a.v != b.v ||
        a.ball_time != b.ball_time || a.up != b.up || a.angle != b.angle ||
        a.drop_up != b.drop_up || now.game.ball_score != s.game.ball_score || now.done != s.done) {
      throw UserError(std::string(what) +
                      ": the ball did not replay to the saved state "
                      "(another version of pinball, or of its table?)");
    }
    env_.restore(s);
  }

  F64Array obs() const {
    F64Array a(env_.layout().size());
    env_.write_obs(a.mutable_data());
    return a;
  }
  py::dict step_info(const TimeStep& ts) const {
    py::dict d;
    d["ticks"] = ts.ticks;
    d["ball_end"] = ball_end_name(env_.ball_end());
    d["score"] = env_.score();
    if (actions_ != ActionSet::kPaper) d["launch"] = env_.launch();
    return d;
  }

  SeededEnv env_;
  int render_w_, render_h_;
  bool hud_ = true;
  std::unique_ptr<FrameRenderer> frame_;
};

// The base seeds of n environments: derive_seed(seed, i), or one given int per env.
std::vector<std::uint64_t> batch_seeds(const py::handle& seed, int n) {
  std::vector<std::uint64_t> s;
  if (!seed.is_none() && !PyIndex_Check(seed.ptr()) && py::isinstance<py::sequence>(seed) &&
      !py::isinstance<py::str>(seed)) {
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(seed);
    if (static_cast<int>(seq.size()) != n) {
      throw py::value_error("seed must be an int, None or a sequence of " + std::to_string(n) +
                            " ints, got a sequence of " + std::to_string(seq.size()));
    }
    for (const py::handle& h : seq) s.push_back(to_seed(h, "each seed"));
    return s;
  }
  const std::uint64_t base = to_seed(seed, "seed");
  for (int i = 0; i < n; ++i) s.push_back(derive_seed(base, static_cast<std::uint64_t>(i)));
  return s;
}

constexpr auto kAutoresets =
    enum_names<Autoreset::kDisabled>({"same-step", "next-step", "disabled"});

// n environments stepped in C++ over a thread pool (pinball.VectorEnv wraps it).
class PyVectorEnv : public EnvSpaces {
 public:
  PyVectorEnv(int n, const std::string& table, const py::object& seed, int num_threads,
              const std::string& actions, const std::string& observation,
              const std::string& autoreset)
      // In braces: made in this order, so a bad action set is reported before a bad table.
      : EnvSpaces{parse_action_set(actions), parse_obs_kind(observation),
                  load_shared_table(check_n(n, table))},
        batch_(table_, batch_seeds(seed, n),
               num_threads > 0 ? num_threads : std::min(n, hardware_threads()), actions_, obs_kind_,
               parse_name(kAutoresets, "autoreset_mode", autoreset)) {
    if (num_threads < 0) throw py::value_error("num_threads must be >= 0 (0: automatic)");
  }

  // `mask`: None, or n bools: only the envs it marks start a new ball (Gymnasium's
  // options["reset_mask"]). info["_reset"] tells which did.
  py::tuple reset(const py::object& seed, const py::object& mask) {
    std::vector<std::uint64_t> seeds;
    if (!seed.is_none()) seeds = batch_seeds(seed, batch_.size());
    const py::ssize_t n = batch_.size();
    std::vector<char> flags;
    if (!mask.is_none()) {
      const auto m = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(mask);
      if (!m || m.ndim() != 1 || m.shape(0) != n) {
        PyErr_Clear();
        throw py::value_error("reset_mask must be a 1-D bool array of " + std::to_string(n) +
                              " values");
      }
      flags.assign(m.data(), m.data() + n);
    }
    F64Array obs({n, static_cast<py::ssize_t>(batch_.layout().size())});
    F64Array reward(n), score(n);
    py::array_t<std::int8_t> ball_end(n);
    py::array_t<std::int64_t> episode(n);
    py::array_t<std::uint64_t> ball_seed(n);
    py::array_t<bool> launch(n), was_reset(n);
    BatchOut out;
    out.obs = obs.mutable_data();
    out.reward = reward.mutable_data();
    out.score = score.mutable_data();
    out.ball_end = ball_end.mutable_data();
    out.episode = episode.mutable_data();
    out.launch = launch.mutable_data();
    out.was_reset = was_reset.mutable_data();
    out.seed = ball_seed.mutable_data();
    {
      const BusyGuard busy(busy_, "this VectorEnv");
      py::gil_scoped_release release;
      gil_held_while_stepping_ = PyGILState_Check() != 0;
      batch_.reset(seed.is_none() ? nullptr : &seeds, out,
                   flags.empty() ? nullptr : reinterpret_cast<const bool*>(flags.data()));
    }
    py::dict info;
    info["reward"] = reward;
    info["score"] = score;
    info["ball_end"] = ball_end;
    info["ball"] = episode;
    info["seed"] = ball_seed;
    if (actions_ != ActionSet::kPaper) info["launch"] = launch;
    info["_reset"] = was_reset;
    return py::make_tuple(obs, info);
  }

  py::tuple step(const py::handle& actions) { return step_rows(actions, nullptr); }

  // VectorEnv.send: only the envs `env_ids` names step (distinct indices in [0, n)), row k of
  // every result being env env_ids[k]'s, and info["env_id"] saying so.
  py::tuple step_envs(const py::handle& actions, const py::handle& env_ids) {
    const std::vector<int> ids = to_env_ids(env_ids);
    py::tuple t = step_rows(actions, &ids);
    py::array_t<std::int64_t> id_array(static_cast<py::ssize_t>(ids.size()));
    std::copy(ids.begin(), ids.end(), id_array.mutable_data());
    t[4].cast<py::dict>()["env_id"] = id_array;
    return t;
  }

 private:
  // A 1-D array-like of distinct env indices in [0, n), at least one.
  std::vector<int> to_env_ids(const py::handle& h) const {
    const int n = batch_.size();
    const py::array a = py::array::ensure(h);
    if (!a) {
      PyErr_Clear();
      throw py::type_error("env_ids must be a 1-D array of env indices, not " + type_name(h));
    }
    const char kind = a.dtype().kind();
    if (kind != 'i' && kind != 'u') {
      throw py::type_error("env_ids must be integers in [0, " + std::to_string(n) +
                           "), got dtype " + py::str(a.dtype()).cast<std::string>());
    }
    if (a.ndim() != 1 || a.shape(0) < 1) {
      throw py::value_error("env_ids must be a 1-D array of at least one env index, got shape " +
                            py::str(a.attr("shape")).cast<std::string>());
    }
    // As int64, past-range unsigned values clamped to n (out of range either way).
    std::vector<long long> v(static_cast<std::size_t>(a.shape(0)));
    if (kind == 'u') {
      const auto u = py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>(a);
      for (std::size_t k = 0; k < v.size(); ++k) {
        v[k] =
            u.data()[k] > static_cast<std::uint64_t>(n) ? n : static_cast<long long>(u.data()[k]);
      }
    } else {
      const auto s64 = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>(a);
      std::copy(s64.data(), s64.data() + v.size(), v.begin());
    }
    std::vector<int> ids;
    std::vector<bool> seen(static_cast<std::size_t>(n), false);
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (v[k] < 0 || v[k] >= n) {
        throw py::value_error("env_ids[" + std::to_string(k) + "] must be an env index in [0, " +
                              std::to_string(n) + "), got " +
                              py::str(a.attr("__getitem__")(k)).cast<std::string>());
      }
      if (seen[static_cast<std::size_t>(v[k])]) {
        throw py::value_error("env_ids names env " + std::to_string(v[k]) + " twice");
      }
      seen[static_cast<std::size_t>(v[k])] = true;
      ids.push_back(static_cast<int>(v[k]));
    }
    return ids;
  }

  // step() of every env (ids null) or of the envs `ids` names, in that order.
  py::tuple step_rows(const py::handle& actions, const std::vector<int>* ids) {
    const int count = ids ? static_cast<int>(ids->size()) : batch_.size();
    const std::vector<std::int64_t> a = to_actions(actions, count, actions_);
    const py::ssize_t n = count, d = batch_.layout().size();
    F64Array obs({n, d}), final_obs({n, d}), reward(n), score(n), reset_reward(n);
    py::array_t<bool> terminated(n), truncated(n), was_reset(n);
    py::array_t<std::int64_t> ticks(n), episode(n);
    py::array_t<std::int8_t> ball_end(n);
    py::array_t<bool> launch(n);
    BatchOut out{obs.mutable_data(),       reward.mutable_data(),    terminated.mutable_data(),
                 truncated.mutable_data(), ticks.mutable_data(),     ball_end.mutable_data(),
                 score.mutable_data(),     final_obs.mutable_data(), reset_reward.mutable_data(),
                 episode.mutable_data(),   launch.mutable_data(),    was_reset.mutable_data()};
    {
      const BusyGuard busy(busy_, "this VectorEnv");
      py::gil_scoped_release release;
      gil_held_while_stepping_ = PyGILState_Check() != 0;  // for the tests
      batch_.step(a.data(), out, ids ? ids->data() : nullptr, count);
    }
    py::dict info;
    info["ticks"] = ticks;
    info["ball_end"] = ball_end;
    info["score"] = score;
    if (batch_.autoreset() == Autoreset::kSameStep) info["final_obs"] = final_obs;
    info["reset_reward"] = reset_reward;
    info["ball"] = episode;
    if (actions_ != ActionSet::kPaper) info["launch"] = launch;
    info["_reset"] = was_reset;
    return py::make_tuple(obs, reward, terminated, truncated, info);
  }

 public:
  std::vector<std::uint64_t> seeds() const {
    std::vector<std::uint64_t> s;
    for (int i = 0; i < batch_.size(); ++i) s.push_back(batch_.env(i).base_seed());
    return s;
  }
  const BatchEnv& batch() const { return batch_; }
  bool gil_held_while_stepping() const { return gil_held_while_stepping_; }

 private:
  static const std::string& check_n(int n, const std::string& table) {
    if (n < 1) throw py::value_error("n must be at least 1, got " + std::to_string(n));
    return table;
  }

  BatchEnv batch_;
  bool gil_held_while_stepping_ = true;
  bool busy_ = false;
};

// "(a, b)" for messages.
std::string shape_string(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string sizes_string(const std::vector<int>& sizes) {
  std::string s;
  for (std::size_t i = 0; i < sizes.size(); ++i) s += (i ? ", " : "") + std::to_string(sizes[i]);
  return s;
}

// Layer l's weights (sizes[l+1] x sizes[l], as torch.nn.Linear.weight: out x in) and biases
// as new float32 arrays.
py::tuple layer_arrays(const Mlp& net, int l) {
  const MatrixF& w = net.weight(l);
  const VectorF& b = net.bias(l);
  py::array_t<float> W({static_cast<py::ssize_t>(w.rows()), static_cast<py::ssize_t>(w.cols())});
  for (Eigen::Index i = 0; i < w.rows(); ++i) {
    for (Eigen::Index j = 0; j < w.cols(); ++j) W.mutable_at(i, j) = w(i, j);
  }
  py::array_t<float> B(static_cast<py::ssize_t>(b.size()));
  std::copy(b.data(), b.data() + b.size(), B.mutable_data());
  return py::make_tuple(W, B);
}

// The raw outputs of `net` for a batch `x` (n x inputs, row-major float32: one sample per row,
// which is the column-major inputs x n the network takes): n x outputs float32.
py::array_t<float> forward_batch(const Mlp& net, const F32Array& x) {
  const py::ssize_t n = x.shape(0);
  py::array_t<float> y({n, static_cast<py::ssize_t>(net.outputs())});
  if (n > 0) {
    Mlp::Workspace ws;
    net.forward(x.data(), static_cast<int>(n), y.mutable_data(), ws);
  }
  return y;
}

// dqn's network from (W, b) pairs: make_agent("dqn", table, settings), the layers checked
// against its network and copied in, compact(), save_agent(path). The file is a small one (the
// online network only), as `pinball train --small` writes.
void write_dqn_agent(const std::string& table, const std::string& path,
                     const std::vector<std::string>& settings, const py::sequence& layers) {
  auto spec = load_shared_table(table);
  std::unique_ptr<Agent> agent = make_agent("dqn", *spec, settings);
  auto* dqn = dynamic_cast<DqnAgent*>(agent.get());
  if (!dqn) throw std::logic_error("make_agent(\"dqn\") did not make a DqnAgent");
  Mlp net = dqn->network();
  const std::vector<int>& sizes = net.sizes();
  const std::string which =
      "dqn's network on table '" + spec->name + "' (sizes " + sizes_string(sizes) + ")";
  if (static_cast<int>(py::len(layers)) != net.layers()) {
    throw py::value_error(which + " has " + std::to_string(net.layers()) + " layers, got " +
                          std::to_string(py::len(layers)) + " (W, b) pairs");
  }
  for (int l = 0; l < net.layers(); ++l) {
    const std::string name = "layer " + std::to_string(l);
    const py::object item = layers[static_cast<std::size_t>(l)];
    if (!py::isinstance<py::sequence>(item) || py::isinstance<py::str>(item) ||
        py::len(item) != 2) {
      throw py::type_error(name + " must be a (W, b) pair, not " + type_name(item));
    }
    const py::sequence pair = py::reinterpret_borrow<py::sequence>(item);
    const F32Array W = F32Array::ensure(pair[0]);
    const F32Array b = F32Array::ensure(pair[1]);
    if (!W || !b) {
      PyErr_Clear();
      throw py::type_error(name + ": W and b must be arrays of numbers");
    }
    const int out = sizes[static_cast<std::size_t>(l) + 1], in = sizes[static_cast<std::size_t>(l)];
    if (W.ndim() != 2 || W.shape(0) != out || W.shape(1) != in) {
      throw py::value_error(name + ": W must have shape (" + std::to_string(out) + ", " +
                            std::to_string(in) + ") (out, in) for " + which + ", got " +
                            shape_string(W));
    }
    if (b.ndim() != 1 || b.shape(0) != out) {
      throw py::value_error(name + ": b must have shape (" + std::to_string(out) + ",) for " +
                            which + ", got " + shape_string(b));
    }
    MatrixF& w = net.weight(l);
    VectorF& bias = net.bias(l);
    for (int i = 0; i < out; ++i) {
      for (int j = 0; j < in; ++j) {
        const float v = W.at(i, j);
        if (!std::isfinite(v)) {
          throw py::value_error(name + ": W[" + std::to_string(i) + ", " + std::to_string(j) +
                                "] is not finite");
        }
        w(i, j) = v;
      }
      const float v = b.at(i);
      if (!std::isfinite(v)) {
        throw py::value_error(name + ": b[" + std::to_string(i) + "] is not finite");
      }
      bias(i) = v;
    }
  }
  dqn->set_network(net);
  dqn->compact();
  save_agent(path, *dqn, *spec, TrainState{});
}

// A built-in agent or a loaded agent file, acting greedily on flat observations: the paper
// layout, or the state vector for an agent that reads it (Agent::wants_state).
class PyAgent {
 public:
  PyAgent(std::unique_ptr<Agent> agent, std::shared_ptr<const TableSpec> table)
      : agent_(std::move(agent)),
        table_(std::move(table)),
        layout_(obs_layout(*table_, agent_->wants_state() ? ObsKind::kState : ObsKind::kPaper)) {}

  // With `env` (a pinball.make() environment, or its _core.Env), obs must be env's current
  // observation, env must use the agent's action set and observation layout, and the agent
  // acts on env's exact observation: an agent that plans with a model (Cheat) plans from env's
  // exact state, as in `pinball eval`, and a launch decision is known in either layout. Without
  // it, from the observation alone (the ball in a fresh game; with the state vector, the
  // vector itself and its at_launch entry).
  int act(const F64Array& obs, const py::object& env) {
    if (obs.ndim() != 1 || obs.shape(0) != layout_.size()) {
      throw py::value_error("obs must have shape (" + std::to_string(layout_.size()) +
                            ",) for table '" + table_->name + "'" + layout_note());
    }
    busy_guard();
    if (env.is_none()) return agent_->act(read_obs(layout_, *table_, obs.data()));
    const py::object e = py::hasattr(env, "_env") ? env.attr("_env") : env;
    const PyEnv& pe = e.cast<const PyEnv&>();
    const Game& g = pe.env().env().game();
    if (g.table().name != table_->name) {
      throw py::value_error("env plays table '" + g.table().name + "', this agent '" +
                            table_->name + "'");
    }
    check_env(pe.action_set(), pe.obs_kind());
    std::vector<double> live(static_cast<std::size_t>(layout_.size()));
    pe.env().write_obs(live.data());
    if (!std::equal(live.begin(), live.end(), obs.data())) {
      throw py::value_error(
          "obs is not env's current observation (pass the obs env last "
          "returned, or no env)");
    }
    Observation o = pe.env().env().observation();
    o.game = &g;
    return agent_->act(o);
  }

  py::array_t<std::int64_t> act_batch(const F64Array& obs) {
    if (obs.ndim() != 2 || obs.shape(1) != layout_.size()) {
      throw py::value_error("obs must have shape (n, " + std::to_string(layout_.size()) +
                            ") for table '" + table_->name + "'" + layout_note());
    }
    busy_guard();
    const py::ssize_t n = obs.shape(0);
    py::array_t<std::int64_t> out(n);
    for (py::ssize_t i = 0; i < n; ++i) {
      out.mutable_data()[i] = agent_->act(read_obs(layout_, *table_, obs.data(i, 0)));
    }
    return out;
  }

  // dqn only: the network's raw outputs for a batch of state vectors (n x state size), n x
  // actions float32; q_values multiplies them by reward_scale (points, float64). A 1-D obs is
  // one sample and gives a 1-D result.
  py::array network_outputs(const F64Array& obs) const {
    const DqnAgent& d = dqn("network_outputs");
    busy_guard();
    return forward_batch(d.network(), state_batch(obs, "network_outputs"))
        .reshape(result_shape(obs, d.network().outputs()));
  }
  py::array q_values(const F64Array& obs) const {
    const DqnAgent& d = dqn("q_values");
    busy_guard();
    const py::array_t<float> raw = forward_batch(d.network(), state_batch(obs, "q_values"));
    const double scale = d.params().get("reward_scale");
    F64Array out(result_shape(obs, d.network().outputs()));
    const float* r = raw.data();
    double* o = out.mutable_data();
    for (py::ssize_t i = 0; i < raw.size(); ++i) o[i] = static_cast<double>(r[i]) * scale;
    return out;
  }
  std::vector<int> network_sizes() const { return dqn("network_sizes").network().sizes(); }
  py::list network_weights() const {
    const Mlp& net = dqn("network_weights").network();
    busy_guard();
    py::list l;
    for (int i = 0; i < net.layers(); ++i) l.append(layer_arrays(net, i));
    return l;
  }
  // The agent's hyper-parameters (pinball agents; a loaded file's own), {} for agents without.
  py::dict parameters() const {
    py::dict d;
    if (const auto* p = dynamic_cast<const ParamAgent*>(agent_.get())) {
      for (const Param& x : p->params().all()) {
        if (x.integer) {
          d[py::str(x.name)] = static_cast<long long>(x.value);
        } else {
          d[py::str(x.name)] = x.value;
        }
      }
    }
    return d;
  }

  // Refuses an environment whose actions or observations are not the agent's.
  void check_env(ActionSet actions, ObsKind kind) const {
    const ActionSet mine = agent_->action_set();
    if (actions != mine) {
      throw py::value_error(
          "agent '" + agent_->name() + "' chooses among the " + action_set_name(mine) +
          " action set's " + std::to_string(action_count(mine)) + " actions, but env takes the " +
          action_set_name(actions) + " set's " + std::to_string(action_count(actions)) +
          ": make the env with actions='" + action_set_name(mine) + "'");
    }
    if (kind != layout_.kind) {
      throw py::value_error("agent '" + agent_->name() + "' reads the " +
                            obs_kind_name(layout_.kind) + " observation, but env gives the " +
                            obs_kind_name(kind) + " one: make the env with observation='" +
                            obs_kind_name(layout_.kind) + "'");
    }
  }

  ActionSet action_set() const { return agent_->action_set(); }
  ObsKind obs_kind() const { return layout_.kind; }

  py::dict evaluate(std::int64_t balls, const py::object& seed) {
    if (balls < 1) throw py::value_error("balls must be at least 1");
    const std::uint64_t s = to_seed(seed, "seed");
    EvalResult r;
    {
      const BusyGuard busy(busy_, "this agent");
      py::gil_scoped_release release;
      r = pinball::evaluate(*agent_, *table_, balls, s);
    }
    py::dict d;
    d["agent"] = agent_->name();
    d["table"] = table_->name;
    d["seed"] = s;
    d["balls"] = balls;
    d["mean_score"] = r.stats.mean();
    d["std_score"] = r.stats.stddev();
    const double half = r.stats.ci95_half_width();
    d["ci95"] = py::make_tuple(r.stats.mean() - half, r.stats.mean() + half);
    d["ball_scores"] =
        py::array_t<double>(static_cast<py::ssize_t>(r.ball_scores.size()), r.ball_scores.data());
    d["decisions"] = r.decisions;
    d["steps"] = r.steps;
    for (int e = 1; e < 5; ++e) d[to_string(static_cast<BallEnd>(e))] = r.ends[e];
    return d;
  }

  std::string name() const { return agent_->name(); }
  const TableSpec& table() const { return *table_; }

 private:
  void busy_guard() const {
    if (busy_) throw std::runtime_error("this agent is busy in evaluate() on another thread");
  }
  const DqnAgent& dqn(const char* what) const {
    const auto* d = dynamic_cast<const DqnAgent*>(agent_.get());
    if (!d) {
      throw py::type_error(std::string(what) + " needs a dqn agent (a network); this agent is '" +
                           agent_->name() + "'");
    }
    return *d;
  }
  // obs (d,) or (n, d) as n x d float32 (exact: every state entry came from a float).
  F32Array state_batch(const F64Array& obs, const char* what) const {
    const py::ssize_t d = layout_.size();
    if (!((obs.ndim() == 1 && obs.shape(0) == d) || (obs.ndim() == 2 && obs.shape(1) == d))) {
      throw py::value_error(std::string(what) + ": obs must have shape (" + std::to_string(d) +
                            ",) or (n, " + std::to_string(d) + ") for table '" + table_->name +
                            "', got " + shape_string(obs) + layout_note());
    }
    const py::ssize_t n = obs.ndim() == 1 ? 1 : obs.shape(0);
    F32Array x({n, d});
    const double* in = obs.data();
    float* out = x.mutable_data();
    for (py::ssize_t i = 0; i < n * d; ++i) out[i] = static_cast<float>(in[i]);
    return x;
  }
  static std::vector<py::ssize_t> result_shape(const F64Array& obs, int outputs) {
    if (obs.ndim() == 1) return {outputs};
    return {obs.shape(0), outputs};
  }
  std::string layout_note() const {
    if (layout_.kind == ObsKind::kPaper) return "";
    return " (agent '" + agent_->name() + "' reads the " + obs_kind_name(layout_.kind) +
           " observation: make the env with observation='" + obs_kind_name(layout_.kind) + "')";
  }

  std::unique_ptr<Agent> agent_;
  std::shared_ptr<const TableSpec> table_;
  ObsLayout layout_;
  bool busy_ = false;  // in evaluate(), without the GIL
};

std::unique_ptr<PyAgent> make_py_agent(const std::string& name, const std::string& table,
                                       const std::vector<std::string>& settings) {
  auto spec = load_shared_table(table);
  auto agent = make_agent(name, *spec, settings);
  return std::make_unique<PyAgent>(std::move(agent), std::move(spec));
}

std::unique_ptr<PyAgent> load_py_agent(const std::string& path, const std::string& table,
                                       const std::string& kind) {
  auto spec = load_shared_table(table);
  LoadedAgent loaded = load_agent(path, *spec, kind);
  return std::make_unique<PyAgent>(std::move(loaded.agent), std::move(spec));
}

}  // namespace

void bind_env_spaces(py::module_& m);
void bind_env(py::module_& m);
void bind_vector_env(py::module_& m);
void bind_agents(py::module_& m);

// The members Env and VectorEnv share; before them (pybind11 needs a base class first).
void bind_env_spaces(py::module_& m) {
  py::class_<EnvSpaces>(m, "_EnvSpaces",
                        "The table, actions and observations of an Env or a VectorEnv")
      .def_property_readonly("table_name", [](const EnvSpaces& e) { return e.table().name; })
      .def_property_readonly("table_path", [](const EnvSpaces& e) { return e.table().source_path; })
      .def_property_readonly("observation_names",
                             [](const EnvSpaces& e) { return obs_names(e.table(), e.obs_kind()); })
      .def_property_readonly(
          "observation_low",
          [](const EnvSpaces& e) { return bounds_array(e.table(), e.obs_kind(), false); })
      .def_property_readonly(
          "observation_high",
          [](const EnvSpaces& e) { return bounds_array(e.table(), e.obs_kind(), true); })
      .def_property_readonly("observation_layout",
                             [](const EnvSpaces& e) { return obs_kind_name(e.obs_kind()); })
      .def_property_readonly("action_set",
                             [](const EnvSpaces& e) { return action_set_name(e.action_set()); })
      .def_property_readonly("action_count",
                             [](const EnvSpaces& e) { return action_count(e.action_set()); })
      .def_property_readonly("action_names", [](const EnvSpaces& e) {
        return action_names_of(e.action_set(), false);
      });
}

void bind_env(py::module_& m) {
  py::class_<PyEnv, EnvSpaces>(m, "Env", "One pinball environment (use pinball.make)")
      .def(py::init<const std::string&, const py::object&, int, int, const std::string&,
                    const std::string&, bool>(),
           py::arg("table"), py::arg("seed") = py::none(), py::arg("render_width") = 0,
           py::arg("render_height") = 480, py::arg("actions") = "paper",
           py::arg("observation") = "paper", py::arg("hud") = true)
      .def("reset", &PyEnv::reset, py::arg("seed") = py::none(), py::arg("ball") = py::none())
      .def("step", &PyEnv::step, py::arg("action"))
      .def("copy", &PyEnv::copy)
      .def("__copy__", &PyEnv::copy)
      .def(
          "__deepcopy__", [](const PyEnv& e, const py::dict&) { return e.copy(); }, py::arg("memo"))
      .def(py::pickle([](const PyEnv& e) { return e.getstate(); },
                      [](const py::dict& d) { return PyEnv::from_state(d); }))
      .def("render", &PyEnv::render)
      .def("legal_actions", &PyEnv::legal_actions)
      .def("close", &PyEnv::close)
      .def_property_readonly("needs_reset", [](const PyEnv& e) { return e.env().needs_reset(); })
      .def_property_readonly("hud", &PyEnv::hud)
      .def_property_readonly("base_seed", [](const PyEnv& e) { return e.env().base_seed(); })
      .def_property_readonly("episode", [](const PyEnv& e) { return e.env().ball_index(); })
      .def_property_readonly("launch_action_names",
                             [](const PyEnv& e) {
                               return e.env().env().launch_decisions()
                                          ? action_names_of(e.action_set(), true)
                                          : py::tuple();
                             })
      .def_property_readonly("launch_decisions",
                             [](const PyEnv& e) { return e.env().env().launch_decisions(); })
      .def_property_readonly(
          "launch", [](const PyEnv& e) { return !e.env().needs_reset() && e.env().launch(); })
      .def_property_readonly("time_step", [](const PyEnv& e) { return e.table().time_step; })
      .def_property_readonly("total_ticks",
                             [](const PyEnv& e) { return e.env().env().total_ticks(); });
}

void bind_vector_env(py::module_& m) {
  py::class_<PyVectorEnv, EnvSpaces>(m, "VectorEnv",
                                     "n environments stepped in C++ (use pinball.VectorEnv)")
      .def(py::init<int, const std::string&, const py::object&, int, const std::string&,
                    const std::string&, const std::string&>(),
           py::arg("n"), py::arg("table"), py::arg("seed") = py::none(), py::arg("num_threads") = 0,
           py::arg("actions") = "paper", py::arg("observation") = "paper",
           py::arg("autoreset") = "same-step")
      .def("reset", &PyVectorEnv::reset, py::arg("seed") = py::none(),
           py::arg("reset_mask") = py::none())
      .def_property_readonly(
          "autoreset", [](const PyVectorEnv& v) { return kAutoresets[v.batch().autoreset()]; })
      .def("step", &PyVectorEnv::step, py::arg("actions"))
      .def("step_envs", &PyVectorEnv::step_envs, py::arg("actions"), py::arg("env_ids"))
      .def_property_readonly("num_envs", [](const PyVectorEnv& v) { return v.batch().size(); })
      .def_property_readonly("num_threads",
                             [](const PyVectorEnv& v) { return v.batch().threads(); })
      .def_property_readonly("seeds", &PyVectorEnv::seeds)
      .def_property_readonly("_gil_held_while_stepping", &PyVectorEnv::gil_held_while_stepping);
}

void bind_agents(py::module_& m) {
  py::class_<PyAgent>(m, "Agent", "A built-in agent or a loaded agent file (greedy)")
      .def("act", &PyAgent::act, py::arg("obs"), py::arg("env") = py::none())
      .def("act_batch", &PyAgent::act_batch, py::arg("obs"))
      .def("evaluate", &PyAgent::evaluate, py::arg("balls"), py::arg("seed") = 1)
      .def_property_readonly("name", &PyAgent::name)
      .def_property_readonly("table_name", [](const PyAgent& a) { return a.table().name; })
      .def_property_readonly("action_set",
                             [](const PyAgent& a) { return action_set_name(a.action_set()); })
      .def_property_readonly("action_count",
                             [](const PyAgent& a) { return action_count(a.action_set()); })
      .def_property_readonly(
          "action_names", [](const PyAgent& a) { return action_names_of(a.action_set(), false); })
      .def_property_readonly("observation_layout",
                             [](const PyAgent& a) { return obs_kind_name(a.obs_kind()); })
      .def("network_outputs", &PyAgent::network_outputs, py::arg("obs"))
      .def("q_values", &PyAgent::q_values, py::arg("obs"))
      .def("network_weights", &PyAgent::network_weights)
      .def_property_readonly("network_sizes", &PyAgent::network_sizes)
      .def_property_readonly("parameters", &PyAgent::parameters)
      .def_property_readonly("env_kwargs", [](const PyAgent& a) {
        py::dict d;
        d["actions"] = action_set_name(a.action_set());
        d["observation"] = obs_kind_name(a.obs_kind());
        return d;
      });
  m.def("make_agent", &make_py_agent, py::arg("name"), py::arg("table"),
        py::arg("settings") = std::vector<std::string>{});
  m.def("load_agent", &load_py_agent, py::arg("path"), py::arg("table"), py::arg("kind") = "");
  m.def("write_dqn_agent", &write_dqn_agent, py::arg("table"), py::arg("path"), py::arg("settings"),
        py::arg("layers"));
  m.def("agent_names", &agent_names);
  m.def(
      "action_names",
      [](const std::string& actions, bool launch) {
        return action_names_of(parse_action_set(actions), launch);
      },
      py::arg("actions"), py::arg("launch") = false);
  m.def("agent_description", &agent_description, py::arg("name"));
}

}  // namespace pinball::python

PYBIND11_MODULE(_core, m) {
  using namespace pinball::python;
  m.doc() = "pinball's simulator (C++); use the pinball package, not this module";
  static py::exception<pinball::UserError> user_error(m, "UserError", PyExc_ValueError);
  static py::exception<pinball::TableError> table_error(m, "TableError", user_error.ptr());
  static py::exception<ResetNeededError> reset_needed(m, "ResetNeeded", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ResetNeededError& e) {
      PyErr_SetString(reset_needed.ptr(), e.what());
    } catch (const pinball::TableError& e) {
      PyErr_SetString(table_error.ptr(), e.what());
    } catch (const pinball::UserError& e) {
      PyErr_SetString(user_error.ptr(), e.what());
    }
  });
  bind_env_spaces(m);
  bind_env(m);
  bind_vector_env(m);
  bind_agents(m);
  m.def("derive_seed", &pinball::derive_seed, py::arg("base"), py::arg("stream"),
        "The seed of ball `stream` of a run with seed `base` (splitmix64 mixing)");
  m.def("hardware_threads", &hardware_threads);
  m.def("shipped_tables", &pinball::shipped_tables,
        "The names of the shipped tables (tables_dir()'s *.toml), in order");
  m.def(
      "tables_dir", []() { return pinball::tables_dir(); },
      "Where the shipped tables are found ($PINBALL_TABLES_DIR, beside the module, XDG)");
  m.attr("__version__") = PINBALL_VERSION;
  m.attr("BALL_ENDS") = py::make_tuple("in-play", "drain", "timeout", "stuck", "escaped");
}
