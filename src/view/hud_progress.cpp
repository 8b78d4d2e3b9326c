// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The game's progress on screen ([rules] and [[mode]]; docs/tables.md, docs/frontend.md): the
// HUD's progress line (the mode running with its hits and seconds left, what is lit, the match
// number at game over), the big callouts of the progress events (LOCK LIT, BALL n LOCKED,
// MULTIBALL, JACKPOT, REPLAY, MATCH), shown through the session's messages as the bonus and
// skill-shot messages are, and the spinner blades' turns after each kSpinner event.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "hud.hpp"
#include "paint.hpp"
#include "pinball/view/session.hpp"

namespace pinball::view {

namespace {

// A spinner blade turns this long (wall s) per turn the event counted, at most kMaxSpin.
constexpr double kSpinPerTurn = 0.09, kMaxSpin = 1.2;

std::string grouped_points(std::int64_t v) {
  std::string d = std::to_string(v < 0 ? -v : v), out;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (i > 0 && (d.size() - i) % 3 == 0) out += ',';
    out += d[i];
  }
  return v < 0 ? "-" + out : out;
}

std::string mode_name(const TableSpec& t, int mode) {
  if (mode < 0 || static_cast<std::size_t>(mode) >= t.modes.size()) return "MODE";
  const std::string& n = t.modes[static_cast<std::size_t>(mode)].name;
  return n.empty() ? "MODE " + std::to_string(mode + 1) : paint::upper(n);
}

}  // namespace

namespace hud {

std::string progress_line(const Session& s) {
  const Game& g = s.game();
  const TableSpec& t = s.table();
  std::vector<std::string> items;
  if (g.game_over()) {
    if (g.match_number() >= 0) {
      char b[32];
      std::snprintf(b, sizeof b, "%02d", g.match_number());
      items.push_back("MATCH " + std::string(b));
    }
  } else {
    if (g.mode() >= 0) {
      const ModeSpec& m = t.modes[static_cast<std::size_t>(g.mode())];
      const int left = static_cast<int>(std::ceil(g.mode_time_left() - 1e-9));
      items.push_back(mode_name(t, g.mode()) + " " + std::to_string(g.mode_hits()) + "/" +
                      std::to_string(m.count) + " " + std::to_string(std::max(0, left)) + " s");
    }
    if (g.multiball()) items.push_back("MULTIBALL  JACKPOT " + grouped_points(g.jackpot_value()));
    if (g.lock_lit()) items.push_back("LOCK LIT");
    if (g.extra_ball_lit()) items.push_back("EXTRA BALL LIT");
    if (g.kickback_lit()) items.push_back("KICKBACK LIT");
    // A lit ramp, by name (the first: its arrow is lit too, table_art_shots.cpp).
    for (std::size_t i = 0; i < t.ramps.size(); ++i) {
      if (!g.shot_lit({ShotRef::Kind::kRamp, static_cast<int>(i)})) continue;
      items.push_back(paint::upper(t.ramps[i].name) + " LIT");
      break;
    }
  }
  if (g.replays() > 0)
    items.push_back(g.replays() > 1 ? "REPLAY x" + std::to_string(g.replays()) : "REPLAY");
  std::string out;
  for (const std::string& i : items) out += (out.empty() ? "" : "  \u00b7  ") + i;
  return out;
}

std::optional<Callout> progress_callout(const Event& e, const Game& g, const TableSpec& t) {
  switch (e.kind) {
    case EventKind::kModeStarted:
      return Callout{mode_name(t, e.index), 1.8};
    case EventKind::kModeCompleted:
      return Callout{mode_name(t, e.index) + " COMPLETE: +" + grouped_points(e.points), 2.2};
    case EventKind::kLockLit:
      return Callout{"LOCK LIT", 1.6};
    case EventKind::kLock:
      return Callout{"BALL " + std::to_string(e.index) + " LOCKED", 1.8};
    case EventKind::kMultiball:
      return Callout{"MULTIBALL", 2.2};
    case EventKind::kJackpot:
      return Callout{"JACKPOT " + grouped_points(e.points), 2.0};
    case EventKind::kExtraBallLit:
      return Callout{"EXTRA BALL LIT", 1.6};
    case EventKind::kKickbackLit:
      return Callout{"KICKBACK LIT", 1.4};
    case EventKind::kRampMade:
      return Callout{paint::upper(t.ramps.at(static_cast<std::size_t>(e.index)).name) + " +" +
                         grouped_points(e.points),
                     1.6};
    case EventKind::kOrbitMade:
      return Callout{paint::upper(t.orbits.at(static_cast<std::size_t>(e.index)).name) + " +" +
                         grouped_points(e.points),
                     1.6};
    case EventKind::kReplay:
      return Callout{"REPLAY", 2.2};
    case EventKind::kMatch: {
      char b[32];
      std::snprintf(b, sizeof b, "%02d", e.index);
      return Callout{(e.on ? "MATCH!: " : "MATCH: ") + std::string(b), 4.0};
    }
    default:
      (void)g;
      return std::nullopt;
  }
}

}  // namespace hud

// ---- The session's side: callouts and spinner turns -----------------------------------------

void Session::describe_progress(const Event& e) {
  if (const auto c = hud::progress_callout(e, *game_, table_)) say(c->text, c->seconds, true);
  if (e.kind != EventKind::kSpinner || e.index < 0) return;
  const auto i = static_cast<std::size_t>(e.index);
  if (spins_.size() <= i) spins_.resize(i + 1);
  Spin& sp = spins_[i];
  // A blade still turning goes on from where it is, and comes to rest hanging down (a
  // multiple of pi): its turns and the rest of the half turn it is in.
  sp.rest = std::fmod(spinner_angle(e.index), 2 * kPi);
  const int turns = std::max(1, static_cast<int>(e.value));
  const double part = std::fmod(sp.rest, kPi);
  sp.sweep = 2 * kPi * turns + (part > 1e-9 ? kPi - part : 0);
  sp.born = wall_;
  sp.until = wall_ + std::min(kMaxSpin, kSpinPerTurn * turns);
}

double Session::spinner_angle(int i) const {
  if (i < 0 || static_cast<std::size_t>(i) >= spins_.size()) return 0;
  const Spin& sp = spins_[static_cast<std::size_t>(i)];
  if (wall_ >= sp.until || sp.until <= sp.born) return sp.rest + sp.sweep;
  // Fast at first, slowing to a stop: the eased fraction of its turns done.
  const double u = std::clamp((wall_ - sp.born) / (sp.until - sp.born), 0.0, 1.0);
  const double done = 1 - (1 - u) * (1 - u);
  return sp.rest + sp.sweep * done;
}

bool Session::spinning() const {
  return std::any_of(spins_.begin(), spins_.end(),
                     [&](const Spin& sp) { return wall_ < sp.until; });
}

}  // namespace pinball::view
