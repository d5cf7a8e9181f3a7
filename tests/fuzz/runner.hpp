// The parent: one forked child per sequence (at most `jobs` at once), each killed after the
// time limit (a hang); a signal or a nonzero exit is a crash (under ASan, its report is in the
// child's stderr, kept per failing seed); the child's findings come through a pipe. Prints the
// totals, and for every failure the seed and the command that replays it.
#pragma once

#include <cstdint>
#include <string>

#include "session.hpp"

namespace vh::fuzz {

struct RunOptions {
  std::uint64_t seed = 1;
  long sequences = 100;
  int jobs = 1;
  double timeout = 20.0;         // seconds per sequence
  std::string out_directory;     // stderr of failing children, findings.txt
  std::string replay = "";       // the command that replays a seed (with --seed S --verbose)
  std::size_t memory_limit = 0;  // bytes of address space per child (0: none)
  bool statistics = false;       // print the calls by function and status
};

// Returns the process exit code: 0 if no crash, hang or status mismatch.
int runSequences(const Context& context, const RunOptions& options);

}  // namespace vh::fuzz
