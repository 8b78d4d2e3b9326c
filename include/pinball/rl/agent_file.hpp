// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Agent files: a versioned header (kind, table fingerprint and name, parameters including
// the discretisation, balls trained, RNG state, training progress for --resume), the agent's
// learned state, and a checksum over everything before it. Written to a temporary file,
// flushed and renamed, so a crash never leaves a half-written file. Wrong kind, wrong table,
// truncated or corrupted files are UserErrors naming the file and the problem.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pinball/rl/learner.hpp"

namespace pinball {

// Training progress kept with a checkpoint, so that --resume continues exactly.
struct TrainState {
  std::uint64_t seed = 0;
  std::int64_t balls_done = 0;
  std::int64_t block = 1000;  // balls per learning-curve point
  std::vector<double> curve;  // mean score per completed block
  double block_sum = 0;       // the block in progress
  std::int64_t block_n = 0;
};

inline constexpr std::uint32_t kAgentFileVersion = 1;

void save_agent(const std::string& path, const LearningAgent& agent, const TableSpec& table,
                const TrainState& train);

struct LoadedAgent {
  std::unique_ptr<LearningAgent> agent;
  TrainState train;
};
// Loads any learning agent's file for `table`. If `expect_kind` is not empty the file must
// hold that kind.
LoadedAgent load_agent(const std::string& path, const TableSpec& table,
                       const std::string& expect_kind = "");
// The same from the file's bytes (load_agent reads the file and calls this); `name` stands for
// the file in messages. Throws UserError for anything but a valid file for `table`.
LoadedAgent load_agent_bytes(const std::string& bytes, const std::string& name,
                             const TableSpec& table, const std::string& expect_kind = "");

// The trained agents that ship (docs/agents.md, "Shipped agents"): the file of learner `kind`
// for `table`, <tables_dir()>/agents/<table.name>-<kind>.agent, when there is one whose table
// fingerprint is this table's; empty otherwise. eval, watch, versus and compare use it for a
// learner given by name without --load (--untrained: a fresh agent instead).
std::string shipped_agent_path(const std::string& kind, const TableSpec& table);

// An agent by name as eval, watch, versus and compare make one: a learner that ships trained
// for `table` comes from its shipped file (unless `untrained`), anything else from
// make_agent(name, table, settings). `source` (if given) gets the file used, or "".
std::unique_ptr<Agent> agent_by_name(const std::string& name, const TableSpec& table,
                                     const std::vector<std::string>& settings, bool untrained,
                                     std::string* source = nullptr);

}  // namespace pinball
