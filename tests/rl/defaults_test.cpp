// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The learners' defaults are what the tuning protocol chose (issue 13, docs/agents.md "How the
// defaults were tuned"): read from the tuning's own tables in data/tuning/, not retyped here.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../test_tables.hpp"
#include "rl_support.hpp"

namespace pinball {
namespace {

using testing_support::composite;
using testing_support::learner;
using testing_support::single;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) out.push_back(cell);
  return out;
}

struct Chosen {
  int config = -1;
  std::vector<std::pair<std::string, std::string>> sets;  // key, value as written
};

// The configuration with the best score (the first of equal ones), as tune.py chooses it.
Chosen chosen_in(const std::string& csv) {
  std::ifstream in(std::string(PINBALL_TUNING_DIR) + "/" + csv);
  EXPECT_TRUE(in) << csv;
  std::string line;
  std::getline(in, line);
  const auto header = split(line, ',');
  int score_col = -1, set_col = -1;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "score") score_col = static_cast<int>(i);
    if (header[i] == "set") set_col = static_cast<int>(i);
  }
  EXPECT_GE(score_col, 0);
  EXPECT_GE(set_col, 0);
  Chosen best;
  double best_score = -1e300;
  while (std::getline(in, line)) {
    const auto cells = split(line, ',');
    if (cells.size() != header.size()) continue;
    const double score = std::strtod(cells[static_cast<std::size_t>(score_col)].c_str(), nullptr);
    if (score <= best_score) continue;
    best_score = score;
    best.config = std::atoi(cells[0].c_str());
    best.sets.clear();
    std::istringstream words(cells[static_cast<std::size_t>(set_col)]);
    std::string w;
    while (words >> w) {
      if (w == "--set") continue;
      const auto colon = w.find(':'), eq = w.find('=');
      EXPECT_NE(colon, std::string::npos) << w;
      EXPECT_NE(eq, std::string::npos) << w;
      best.sets.emplace_back(w.substr(colon + 1, eq - colon - 1), w.substr(eq + 1));
    }
  }
  EXPECT_FALSE(best.sets.empty()) << csv;
  return best;
}

void expect_defaults(const std::string& csv, const std::string& agent, const TableSpec& t) {
  const Chosen c = chosen_in(csv);
  const auto a = learner(agent, t);
  for (const auto& [key, value] : c.sets) {
    EXPECT_EQ(a->params().get(key), std::strtod(value.c_str(), nullptr))
        << agent << " " << key << ": the code's default is not configuration " << c.config << " of "
        << csv;
  }
}

TEST(Defaults, AreTheTunedConfigurationOfEachLearnersOwnFigure) {
  expect_defaults("fig5-q.csv", "q", single());
  expect_defaults("fig5-directed-q.csv", "directed-q", single());
  expect_defaults("fig6-switched-q.csv", "switched-q", composite());
  expect_defaults("fig6-cq-l.csv", "cq-l", composite());
  expect_defaults("beyond-tile-q.csv", "tile-q", single());
}

// q was tuned on both tables and has one set of defaults: Figure 5's. Its composite tuning
// chose another configuration, which Figure 6 passes with --set; if that ever became the
// default, this test says that the docs' Figure 6 command no longer needs it.
TEST(Defaults, QsCompositeTuningIsNotItsDefault) {
  const Chosen fig6 = chosen_in("fig6-q.csv");
  EXPECT_EQ(fig6.config, 5);
  const auto a = learner("q", composite());
  bool differs = false;
  for (const auto& [key, value] : fig6.sets)
    differs = differs || a->params().get(key) != std::strtod(value.c_str(), nullptr);
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace pinball
