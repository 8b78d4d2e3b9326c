// The `pinball` command line: parses, dispatches to the command files, maps errors to exit
// codes (0 ok, 1 internal error, 2 bad input, including output that cannot be written).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "pinball/core/check.hpp"

namespace pinball::app {
namespace {

int run(int argc, char** argv) {
  CLI::App app{
      "pinball: a 2D pinball simulation with learning agents, after Winstead (AAAI WS-96-03, "
      "1996)."};
  app.set_version_flag("--version", std::string("pinball ") + PINBALL_VERSION);
  app.require_subcommand(0, 1);

  Registry registry;
  add_eval_command(app, registry);
  add_check_table_command(app, registry);
  add_train_command(app, registry);
  add_agents_command(app, registry);
  add_plot_command(app, registry);
  add_compare_command(app, registry);
  add_experiment_command(app, registry);
  add_paired_command(app, registry);
  add_play_command(app, registry);
  add_watch_command(app, registry);
  add_versus_command(app, registry);
  add_replay_command(app, registry);
  add_demo_command(app, registry);
  add_soak_command(app, registry);

  // `pinball` alone is `pinball play` on the arcade table; so are its options without the word
  // (`pinball --table single`). A first word that is no command is said to be one.
  std::vector<char*> args(argv, argv + argc);
  static char play[] = "play";
  if (argc > 1) {
    const std::string first = argv[1];
    const bool global =
        first == "-h" || first == "--help" || first == "--help-all" || first == "--version";
    if (!first.empty() && first[0] == '-' && !global) {
      args.insert(args.begin() + 1, play);
    } else if (!first.empty() && first[0] != '-') {
      bool known = false;
      std::string names;
      for (const CLI::App* sub : app.get_subcommands({})) {
        known = known || sub->check_name(first);
        names += (names.empty() ? "" : ", ") + sub->get_name();
      }
      if (!known) {
        std::fprintf(stderr,
                     "pinball: error: unknown command '%s' (the commands: %s; see "
                     "pinball --help)\n",
                     first.c_str(), names.c_str());
        return kExitUsage;
      }
    }
  }
  try {
    app.parse(static_cast<int>(args.size()), args.data());
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Worded as every other bad input is: "pinball: error: ...".
    std::fprintf(stderr, "pinball: error: %s\nRun with --help for more information.\n", e.what());
    return kExitUsage;
  }

  try {
    for (const Command& c : registry) {
      if (*c.sub) return c.run();
    }
    return run_default();
  } catch (const UserError& e) {
    std::fprintf(stderr, "pinball: error: %s\n", e.what());
    return kExitUsage;
  }
}

}  // namespace
}  // namespace pinball::app

int main(int argc, char** argv) {
  int rc = 1;
  try {
    rc = pinball::app::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pinball: internal error: %s\n", e.what());
    return 1;
  }
  // Output that never arrived (a full disk, a closed pipe) is an error, not a success: stdout
  // is buffered, so a failed write shows only here.
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int err = errno;
  std::cout.flush();
  if (!flushed || std::ferror(stdout) || !std::cout.good()) {
    std::fprintf(stderr, "pinball: error: cannot write the standard output: %s\n",
                 err ? std::strerror(err) : "a write failed (disk full? closed pipe?)");
    return rc == 0 ? pinball::app::kExitUsage : rc;
  }
  return rc;
}
