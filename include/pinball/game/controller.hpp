// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Something that plays the game through its input path (launch, flipper presses) while the
// front end runs it: an agent adapter (rl layer) or a scripted player. The view knows only
// this interface, never the agents themselves.
#include <string>
#include <vector>

#include "pinball/game/game.hpp"

namespace pinball {

// What an agent can show in the front end's overlay (H): plain data, no agent types.
struct OverlayInfo {
  bool has_grid = false;
  Rect region;                             // the control region
  int cells_x = 0, cells_y = 0;            // grid over the region
  int cell_x = -1, cell_y = -1;            // the ball's current cell (-1: outside)
  std::string last_decision;               // e.g. "flip" / "wait"
  std::vector<std::string> value_labels;   // e.g. action names
  std::vector<double> values;              // e.g. Q-values of the current state
  std::vector<std::string> switch_labels;  // switched-q: the maps
  std::vector<double> switch_probs;        // switched-q: the switch's probabilities
  std::vector<double> heat;  // cells_x * cells_y greedy values (row-major, y up); may be empty
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  // Called before every physics step while a ball is in play; presses flippers via
  // game.press() only.
  virtual void before_step(Game& game) = 0;
  // Called when a ball waits to be launched, just before the launch: the plunge strength, 0..1
  // (Game::launch). 1 unless the controller chooses (an agent with launch decisions).
  virtual double launch_strength(const Game&) { return 1.0; }
  // Called when a ball is put into play.
  virtual void on_launch(Game&) {}
  // Called after every physics step (learning agents record rewards here).
  virtual void after_step(Game&) {}
  // Called when the front end closes: save what must be saved.
  virtual void on_exit() {}
  virtual OverlayInfo overlay(const Game&) const { return {}; }
};

}  // namespace pinball
