// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// write_file_atomic (core/file.hpp): the content arrives whole, devices are refused, and a
// temporary file left by a killed writer is cleaned up while a live writer's is kept. And
// read_small_file: the whole file, or one clear error.
#include "pinball/core/file.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "../test_files.hpp"
#include "pinball/core/check.hpp"

namespace pinball {
namespace {

namespace fs = std::filesystem;

using pinball_test::slurp;

fs::path fresh_dir(const std::string& name) {
  return pinball_test::fresh_dir(name);
}

TEST(AtomicFile, WritesTheWholeContentAndReplacesTheOldFile) {
  const fs::path d = fresh_dir("atomic_write");
  const std::string path = (d / "out.csv").string();
  write_file_atomic(path, "first\n");
  EXPECT_EQ(slurp(path), "first\n");
  const std::string big(3 << 20, 'x');  // several write() calls
  write_file_atomic(path, big);
  EXPECT_EQ(slurp(path), big);
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(AtomicFile, RefusesDevicesAndNamesThePathAndTheKindOfFile) {
  try {
    write_file_atomic("/dev/null", "x", "agent file");
    FAIL() << "wrote over /dev/null";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/null: is not a regular file (the agent file"),
              std::string::npos)
        << e.what();
  }
  const fs::path d = fresh_dir("atomic_missing");
  try {
    write_file_atomic((d / "no" / "x.png").string(), "x", "PNG");
    FAIL() << "wrote into a missing folder";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("x.png: cannot create PNG: No such file"),
              std::string::npos)
        << e.what();
  }
}

TEST(AtomicFile, RemovesTheTemporaryOfAKilledWriterKeepsALiveOnes) {
  const fs::path d = fresh_dir("atomic_stale");
  const pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);  // now a PID with no process
  const std::string path = (d / "q.agent").string();
  const std::string dead = path + ".tmp." + std::to_string(child);
  const std::string live = path + ".tmp." + std::to_string(getppid());
  const std::string other = (d / "other.agent.tmp.").string() + std::to_string(child);
  const std::string odd = path + ".tmp.x1";
  const std::string zero = path + ".tmp.0" + std::to_string(child);  // not as we write a PID
  const std::string date = path + ".tmp.20240101";                   // above any pid_max
  const std::string fresh = (d / "fresh.agent.tmp.").string() + std::to_string(child);
  for (const std::string& f : {dead, live, other, odd, zero, date, fresh}) {
    std::ofstream(f) << "partial";
    if (f != fresh) {  // a killed writer's file is old; a file being written is not
      fs::last_write_time(f, fs::file_time_type::clock::now() - std::chrono::minutes(5));
    }
  }
  write_file_atomic(path, "agent");
  EXPECT_FALSE(fs::exists(dead)) << "a killed writer's temporary file stays behind";
  EXPECT_TRUE(fs::exists(live)) << "a live writer's temporary file was removed";
  EXPECT_TRUE(fs::exists(other)) << "another file's temporary was removed";
  EXPECT_TRUE(fs::exists(odd));
  EXPECT_TRUE(fs::exists(zero));
  EXPECT_TRUE(fs::exists(date)) << "a user's file that only looks like a temporary was removed";
  EXPECT_EQ(slurp(path), "agent");
  // A fresh one (a writer elsewhere, over NFS, whose PID this machine cannot see) is kept.
  write_file_atomic((d / "fresh.agent").string(), "agent");
  EXPECT_TRUE(fs::exists(fresh));
}

// The message of the UserError `f` throws, or "" if it throws none.
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(SmallFile, ReadsTheWholeFileOrSaysWhyNot) {
  const fs::path d = fresh_dir("small_file");
  const std::string path = (d / "t.toml").string();
  { std::ofstream(path, std::ios::binary) << std::string(3000, 'x'); }
  EXPECT_EQ(read_small_file(path, 3000, "table file"), std::string(3000, 'x'));
  EXPECT_EQ(read_file_head(path, 10, "table file"), std::string(10, 'x'));
  EXPECT_EQ(error_of([&] { read_small_file(path, 2048, "table file"); }),
            path + ": table file is too large (3000 bytes; the limit is 2 KiB)");
  EXPECT_EQ(error_of([&] { read_small_file(path, 2999, ""); }),
            path + ": the file is too large (3000 bytes; the limit is 2999 bytes)");
  const std::string missing = (d / "none").string();
  EXPECT_EQ(error_of([&] { read_small_file(missing, 10, "replay"); }),
            missing + ": cannot open replay: no such file");
  EXPECT_EQ(error_of([&] { read_small_file(missing, 10, ""); }),
            missing + ": cannot open: no such file");
  EXPECT_FALSE(read_small_file_if_any(missing, 10, "scores file").has_value());
  EXPECT_EQ(error_of([&] { read_small_file_if_any(d.string(), 10, "scores file"); }),
            d.string() + ": is not a regular file (it is a directory)");
  EXPECT_EQ(error_of([&] { read_small_file("/dev/null", 10, "agent file"); }),
            "/dev/null: is not a regular file");
  EXPECT_EQ(error_of([&] { read_file_head("/dev/null", 10, "agent file"); }),
            "/dev/null: is not a regular file");
}

TEST(SmallFile, TheHeadIsCheckedBeforeTheRestIsRead) {
  const fs::path d = fresh_dir("small_file_head");
  const std::string path = (d / "big").string();
  { std::ofstream(path, std::ios::binary) << "HEAD" << std::string(100000, 'y'); }
  std::string seen;
  const std::string all =
      read_small_file(path, 1 << 20, "", 4, [&](std::string_view h) { seen = std::string(h); });
  EXPECT_EQ(seen, "HEAD");
  EXPECT_EQ(all.size(), 100004u);
  EXPECT_EQ(error_of([&] {
              read_small_file(path, 1 << 20, "", 4, [](std::string_view h) {
                if (h != "PINB") throw UserError("not mine");
              });
            }),
            "not mine");
  const std::string empty = (d / "empty").string();
  { std::ofstream(empty, std::ios::binary); }
  read_small_file(empty, 10, "", 4, [&](std::string_view h) { seen = std::string(h); });
  EXPECT_EQ(seen, "");
}

}  // namespace
}  // namespace pinball
