// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// BM_PhysicsStep's loop as a program of its own, for whole-process timings and instruction
// counts of a fixed number of steps (Google Benchmark picks its own count):
//   pinball_step_loop TABLE STEPS   (TABLE: a shipped table's name, or a path)
// One World, seed 1, launched, stepped STEPS times, relaunched when its ball ends, flippers at
// rest. Prints the launches and the ball's last x (the same for the same build inputs), so a
// timing of a broken build shows. Instructions per step: callgrind's total for STEPS minus
// that for 0 steps (the table's loading), over STEPS.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "pinball/physics/table_loader.hpp"
#include "pinball/physics/world.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: pinball_step_loop TABLE STEPS\n");
    return 2;
  }
  std::string table = argv[1];
  if (table.find('/') == std::string::npos) {
    table = std::string(PINBALL_TABLES_DIR) + "/" + table + ".toml";
  }
  const long steps = std::atol(argv[2]);
  try {
    pinball::World w(pinball::load_table(table), 1);
    w.launch();
    long launches = 0;
    for (long i = 0; i < steps; ++i) {
      w.step();
      if (!w.ball_in_play()) {
        w.launch();
        ++launches;
      }
    }
    std::printf("%ld launches, last x %.17g\n", launches, w.ball_position().x());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pinball_step_loop: %s\n", e.what());
    return 1;
  }
  return 0;
}
