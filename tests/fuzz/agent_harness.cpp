// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Agent-file harness: any bytes are either a valid agent file for the table or a UserError
// naming the file; an accepted agent acts, and its learned state round-trips bit for bit.
#include <charconv>
#include <cstring>
#include <string>

#include "harness.hpp"
#include "pinball/core/hash.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/agent_file.hpp"

namespace pinball::fuzz {

namespace {

const TableSpec& shipped(int i) {
  static const TableSpec tables[2] = {
      load_table(std::string(PINBALL_TABLES_DIR) + "/single.toml"),
      load_table(std::string(PINBALL_TABLES_DIR) + "/composite.toml")};
  return tables[i];
}

void exercise(LoadedAgent& loaded, const TableSpec& table) {
  LearningAgent& a = *loaded.agent;
  const Rect& c = table.control;
  for (int k = 0; k < 9; ++k) {
    Observation o;
    o.position = Vec2(c.x0 + (c.x1 - c.x0) * k / 8.0, c.y0 + (c.y1 - c.y0) * (8 - k) / 8.0);
    o.velocity = Vec2(-6.0 + 1.5 * k, 4.0 - k);
    // A composite state the table can have: the environment never gives any other, and the
    // agents check it (composite_members, table.hpp).
    o.composite = static_cast<std::uint32_t>(k * 0x2f) & ((1u << composite_members(table)) - 1);
    o.in_region = true;
    const int act = a.act(o);
    if (act != kNoop && act != kFlip) throw FuzzFailure("act() gave action " + std::to_string(act));
  }
  // The learned state saves and loads back to the same bytes.
  BinaryWriter w1;
  a.save_state(w1);
  std::vector<std::string> settings;
  for (const Param& p : a.params().all()) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, p.value);
    settings.push_back(p.name + "=" + std::string(buf, res.ptr));
  }
  std::unique_ptr<Agent> base = make_agent(a.name(), table, settings);
  auto* fresh = dynamic_cast<LearningAgent*>(base.get());
  if (!fresh) throw FuzzFailure("kind '" + a.name() + "' is no longer a learner");
  try {
    BinaryReader r(w1.bytes(), "saved state");
    fresh->load_state(r);
    if (r.remaining() != 0) throw FuzzFailure("saved state has trailing bytes");
  } catch (const UserError& e) {
    throw FuzzFailure(std::string("an accepted agent's state does not reload: ") + e.what());
  }
  BinaryWriter w2;
  fresh->save_state(w2);
  if (w1.bytes() != w2.bytes()) throw FuzzFailure("saved state changed on a round trip");
}

void try_load(const std::string& bytes) {
  for (int i = 0; i < 2; ++i) {
    LoadedAgent loaded;
    try {
      loaded = load_agent_bytes(bytes, "fuzz.agent", shipped(i));
    } catch (const UserError& e) {
      if (std::strncmp(e.what(), "fuzz.agent: ", 12) != 0) {
        throw FuzzFailure(std::string("agent-file error not naming the file: ") + e.what());
      }
      continue;
    }
    exercise(loaded, shipped(i));
  }
}

}  // namespace

int agent_one(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  try_load(bytes);
  // Nearly every mutation breaks the checksum; fix it up so the fuzzer explores the header
  // and the learned state behind it too.
  if (bytes.size() >= 8) {
    Hasher h;
    h.add_bytes(bytes.data(), bytes.size() - 8);
    const std::uint64_t sum = h.value();
    std::string fixed = bytes;
    std::memcpy(fixed.data() + fixed.size() - 8, &sum, 8);
    if (fixed != bytes) try_load(fixed);
  }
  return 0;
}

}  // namespace pinball::fuzz
