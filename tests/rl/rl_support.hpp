// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// What the rl tests share: a learning agent by name, a file's bytes.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "pinball/rl/agent.hpp"
#include "pinball/rl/learner.hpp"

namespace pinball::testing_support {

// make_agent(name, t, sets) as the LearningAgent it must be (a test failure if it is not).
inline std::unique_ptr<LearningAgent> learner(const std::string& name, const TableSpec& t,
                                              const std::vector<std::string>& sets = {}) {
  auto a = make_agent(name, t, sets);
  auto* l = dynamic_cast<LearningAgent*>(a.release());
  EXPECT_NE(l, nullptr);
  return std::unique_ptr<LearningAgent>(l);
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace pinball::testing_support
