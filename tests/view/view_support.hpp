// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Helpers shared by the view tests that drive a Session without a window.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "pinball/game/controller.hpp"

namespace pinball::view::view_testing {

// Never flips: a person who does nothing plays the same ball.
class Idle : public Controller {
 public:
  std::string name() const override { return "idle"; }
  void before_step(Game&) override {}
};

// An empty directory of its own under the test's temporary folder.
inline std::string fresh_dir(const std::string& prefix, const std::string& name) {
  const std::string d =
      ::testing::TempDir() + "/" + prefix + "_" + std::to_string(getpid()) + "_" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace pinball::view::view_testing
