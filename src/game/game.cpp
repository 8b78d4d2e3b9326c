#include "pinball/game/game.hpp"

#include "pinball/core/check.hpp"

namespace pinball {

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::kLaunch:
      return "launch";
    case EventKind::kHit:
      return "hit";
    case EventKind::kBonus:
      return "bonus";
    case EventKind::kFlipperStrike:
      return "flipper-strike";
    case EventKind::kBallEnd:
      return "ball-end";
    case EventKind::kGameOver:
      return "game-over";
    case EventKind::kFlipper:
      return "flipper";
    case EventKind::kContact:
      return "contact";
    case EventKind::kDropTarget:
      return "drop-target";
    case EventKind::kBankReset:
      return "bank-reset";
    case EventKind::kRollover:
      return "rollover";
    case EventKind::kLamp:
      return "lamp";
    case EventKind::kSkillShot:
      return "skill-shot";
    case EventKind::kBallSaved:
      return "ball-saved";
    case EventKind::kExtraBall:
      return "extra-ball";
    case EventKind::kEndBonus:
      return "end-bonus";
    case EventKind::kMultiplier:
      return "multiplier";
    case EventKind::kNudge:
      return "nudge";
    case EventKind::kTiltWarning:
      return "tilt-warning";
    case EventKind::kTilt:
      return "tilt";
  }
  return "?";
}

Game::Game(const TableSpec& spec, std::uint64_t seed, int balls_per_game)
    : world_(spec, seed), balls_per_game_(balls_per_game) {
  if (balls_per_game < 1) throw UserError("a game needs at least one ball");
  members_.resize(spec.bonuses.size());
  const auto& bodies = world_.bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].group >= 0)
      members_[static_cast<std::size_t>(bodies[b].group)].push_back(static_cast<int>(b));
  }
  for (const auto& m : members_) {
    if (m.size() > 32) throw UserError("a bonus group has more than 32 members");
  }
  progress_.assign(members_.size(), 0);
  new_game(seed);
}

void Game::new_game(std::uint64_t seed) {
  world_.reset(seed);
  ball_ = 1;
  over_ = false;
  score_ = ball_score_ = 0;
  ball_scores_.clear();
  events_.clear();
  std::fill(progress_.begin(), progress_.end(), 0);
}

std::uint32_t Game::composite_state() const {
  std::uint32_t s = 0;
  int shift = 0;
  for (std::size_t g = 0; g < members_.size(); ++g) {
    s |= progress_[g] << shift;
    shift += static_cast<int>(members_[g].size());
  }
  return s;
}

int Game::composite_bit(int body) const {
  int shift = 0;
  for (const auto& m : members_) {
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (m[i] == body) return shift + static_cast<int>(i);
    }
    shift += static_cast<int>(m.size());
  }
  return -1;
}

void Game::launch() {
  if (!waiting_for_launch()) return;
  ball_score_ = 0;
  std::fill(progress_.begin(), progress_.end(), 0);  // the composite task is per ball
  world_.launch();
  Event& e = emit(EventKind::kLaunch);
  e.value = 1;
  e.at = world_.ball_position();
}

void Game::press(int side, bool up) {
  world_.clear_contacts();
  if (world_.flipper_up(side) != up) {
    Event& e = emit(EventKind::kFlipper);
    e.index = side;
    e.on = up;
    e.at = world_.table().flippers[static_cast<std::size_t>(side)].pivot;
  }
  world_.set_flipper(side, up);
  score_contacts();
  // A strike can end the ball (it flies ahead of the flipper and may leave the table).
  if (world_.has_ball() && world_.ball_end() != BallEnd::kInPlay) finish_ball(world_.ball_end());
}

void Game::step() {
  if (!world_.ball_in_play()) return;
  world_.clear_contacts();
  world_.step();
  score_contacts();
  if (world_.ball_end() != BallEnd::kInPlay) finish_ball(world_.ball_end());
}

void Game::score_contacts() {
  const double hit_speed = table().hit_speed;
  for (const Contact& c : world_.contacts()) {
    const Body& b = world_.bodies()[static_cast<std::size_t>(c.body)];
    if (b.kind == Body::Kind::kFlipper) {
      Event& e = emit(EventKind::kFlipperStrike);
      e.body = c.body;
      e.index = b.index;
      e.speed = c.normal_speed;
      e.at = c.point;
      continue;
    }
    if (b.points <= 0 || c.normal_speed < hit_speed) {
      Event& e = emit(EventKind::kContact);
      e.body = c.body;
      e.speed = c.normal_speed;
      e.at = c.point;
      continue;
    }
    score_ += b.points;
    ball_score_ += b.points;
    {
      Event& e = emit(EventKind::kHit);
      e.body = c.body;
      e.points = b.points;
      e.group = b.group;
      e.speed = c.normal_speed;
      e.at = c.point;
    }
    if (b.group < 0) continue;
    const auto g = static_cast<std::size_t>(b.group);
    const auto& m = members_[g];
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (m[i] == c.body) progress_[g] |= 1u << i;
    }
    const std::uint32_t all = m.size() == 32 ? ~0u : (1u << m.size()) - 1;
    if (progress_[g] == all) {
      const int pts = table().bonuses[g].points;
      score_ += pts;
      ball_score_ += pts;
      progress_[g] = 0;
      Event& e = emit(EventKind::kBonus);
      e.points = pts;
      e.group = b.group;
      e.at = c.point;
    }
  }
  world_.clear_contacts();
}

Event& Game::emit(EventKind kind) {
  Event& e = events_.emplace_back();
  e.kind = kind;
  e.time = world_.ball_time();
  return e;
}

void Game::finish_ball(BallEnd why) {
  last_end_ = why;
  ball_scores_.push_back(ball_score_);
  {
    Event& e = emit(EventKind::kBallEnd);
    e.points = static_cast<int>(ball_score_);
    e.end = why;
    e.at = world_.ball_position();
  }
  world_.remove_ball();  // the RNG stream runs on, so later balls differ
  if (ball_ >= balls_per_game_) {
    over_ = true;
    Event& e = emit(EventKind::kGameOver);
    e.points = static_cast<int>(score_);
    e.end = why;
  } else {
    ++ball_;
  }
}

}  // namespace pinball
