// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/rl/agent_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "pinball/core/file.hpp"
#include "pinball/core/hash.hpp"
#include "pinball/physics/table_paths.hpp"
#include "pinball/rl/agent.hpp"

namespace pinball {

namespace {

constexpr char kMagic[] = "PINBALL-AGENT\n";
constexpr std::size_t kMagicLen = sizeof kMagic - 1;
constexpr std::size_t kMaxFileBytes = std::size_t{1} << 33;  // 8 GiB: far beyond any table

}  // namespace

void save_agent(const std::string& path, const LearningAgent& agent, const TableSpec& table,
                const TrainState& train) {
  BinaryWriter w;
  w.raw(kMagic, kMagicLen);
  w.u32(kAgentFileVersion);
  w.str(agent.name());
  w.u64(table.fingerprint());
  w.str(table.name);
  w.str(agent.params().serialize());
  w.i64(agent.balls_trained());
  for (auto x : agent.rng().state()) w.u64(x);
  w.u64(train.seed);
  w.i64(train.balls_done);
  w.i64(train.block);
  w.f64s(train.curve);
  w.f64(train.block_sum);
  w.i64(train.block_n);
  BinaryWriter payload;
  agent.save_state(payload);
  w.u64(payload.bytes().size());
  w.raw(payload.bytes().data(), payload.bytes().size());
  Hasher h;
  h.add_bytes(w.bytes().data(), w.bytes().size());
  w.u64(h.value());

  write_file_atomic(path, w.bytes(), "agent file");
}

LoadedAgent load_agent(const std::string& path, const TableSpec& table,
                       const std::string& expect_kind) {
  // The header is looked at before the whole file is read: a large file of something else is
  // refused without reading it into memory.
  const std::string bytes =
      read_small_file(path, kMaxFileBytes, "agent file", kMagicLen, [&](std::string_view head) {
        if (head.empty()) throw UserError(path + ": not a pinball agent file (the file is empty)");
        if (head != std::string_view(kMagic, kMagicLen)) {
          throw UserError(path + ": not a pinball agent file (no PINBALL-AGENT header)");
        }
      });
  return load_agent_bytes(bytes, path, table, expect_kind);
}

LoadedAgent load_agent_bytes(const std::string& bytes, const std::string& path,
                             const TableSpec& table, const std::string& expect_kind) {
  if (bytes.size() < kMagicLen || bytes.compare(0, kMagicLen, kMagic) != 0) {
    throw UserError(path + ": not a pinball agent file (no PINBALL-AGENT header)");
  }
  if (bytes.size() < kMagicLen + 4 + 8) throw UserError(path + ": agent file is truncated");
  // Checksum first: a damaged file is reported as such, whatever got damaged.
  {
    std::uint64_t stored;
    std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
    Hasher h;
    h.add_bytes(bytes.data(), bytes.size() - 8);
    if (h.value() != stored) {
      throw UserError(path + ": agent file is corrupted or truncated (checksum mismatch)");
    }
  }
  BinaryReader r(bytes.data() + kMagicLen, bytes.size() - kMagicLen - 8, path);
  const std::uint32_t version = r.u32();
  if (version != kAgentFileVersion) {
    throw UserError(path + ": agent file version " + std::to_string(version) +
                    " is not supported (this pinball reads version " +
                    std::to_string(kAgentFileVersion) + ")");
  }
  const std::string kind = r.str(64);
  if (!expect_kind.empty() && kind != expect_kind) {
    throw UserError(path + ": holds a '" + kind + "' agent, not '" + expect_kind + "'");
  }
  const std::uint64_t fp = r.u64();
  const std::string table_name = r.str(1024);
  if (fp != table.fingerprint()) {
    std::ostringstream os;
    os << path << ": was trained on table '" << table_name << "' (fingerprint " << std::hex << fp
       << "), not on '" << table.name << "' (fingerprint " << table.fingerprint() << ")";
    throw UserError(os.str());
  }
  // The kind, the parameters and the discretisation they give are checked by the agents,
  // whose messages do not know the file: name it here. The agent is built with the file's
  // parameters at once, so its tables are allocated once, at their real size.
  const std::string params = r.str();
  std::vector<std::string> settings;
  for (std::size_t start = 0; start < params.size();) {
    const auto semi = params.find(';', start);
    if (semi == std::string::npos) {
      throw UserError(path + ": bad parameters in the agent file: malformed parameter list");
    }
    settings.push_back(params.substr(start, semi - start));
    start = semi + 1;
  }
  const auto& names = agent_names();
  if (std::find(names.begin(), names.end(), kind) == names.end()) {
    throw UserError(path + ": holds an unknown agent kind '" + kind + "'");
  }
  std::unique_ptr<Agent> base;
  try {
    base = make_agent(kind, table, settings);
  } catch (const UserError& e) {
    throw UserError(path + ": bad parameters in the agent file: " + e.what());
  }
  auto* learner = dynamic_cast<LearningAgent*>(base.get());
  if (!learner) throw UserError(path + ": '" + kind + "' is not a learning agent");
  LoadedAgent out;
  out.agent.reset(learner);
  base.release();
  out.agent->set_balls_trained(r.i64());
  Rng::State s;
  for (auto& x : s) x = r.u64();
  out.agent->rng().set_state(s);
  out.train.seed = r.u64();
  out.train.balls_done = r.i64();
  out.train.block = r.i64();
  out.train.curve = r.f64s(std::size_t{1} << 30);
  out.train.block_sum = r.f64();
  out.train.block_n = r.i64();
  const std::uint64_t n = r.u64();
  if (n != r.remaining()) r.fail("payload size " + std::to_string(n));
  BinaryReader payload(bytes.data() + kMagicLen + r.position(), n, path);
  out.agent->load_state(payload);
  if (payload.remaining() != 0) payload.fail("trailing bytes");
  return out;
}

std::string shipped_agent_path(const std::string& kind, const TableSpec& table) {
  const std::string dir = tables_dir();
  if (dir.empty()) return "";
  const std::string path = dir + "/agents/" + table.name + "-" + kind + ".agent";
  // A table of the same name but other content (an edited copy) has no shipped agent.
  std::string head;
  try {
    head = read_file_head(path, kMagicLen + 4 + 8 + 64 + 8, "agent file");
  } catch (const UserError&) {
    return "";  // none there, or none that can be read
  }
  BinaryReader r(head.data(), head.size(), path);
  try {
    std::string magic(kMagicLen, '\0');
    r.raw(magic.data(), kMagicLen);
    if (magic != kMagic || r.u32() != kAgentFileVersion || r.str(64) != kind) return "";
    if (r.u64() != table.fingerprint()) return "";
  } catch (const UserError&) {
    return "";
  }
  return path;
}

std::unique_ptr<Agent> agent_by_name(const std::string& name, const TableSpec& table,
                                     const std::vector<std::string>& settings, bool untrained,
                                     std::string* source) {
  if (source) source->clear();
  const auto learners = learning_agent_names();
  const bool learns = std::find(learners.begin(), learners.end(), name) != learners.end();
  if (learns && !untrained && settings.empty()) {
    const std::string path = shipped_agent_path(name, table);
    if (!path.empty()) {
      if (source) *source = path;
      return std::move(load_agent(path, table, name).agent);
    }
  }
  return make_agent(name, table, settings);
}

}  // namespace pinball
