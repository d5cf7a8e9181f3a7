#include "runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "sequence.hpp"

namespace vh::fuzz {

namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_interrupted = 0;
void onInterrupt(int) {
  g_interrupted = 1;
}

struct Child {
  pid_t pid = -1;
  std::uint64_t seed = 0;
  int fd = -1;
  Clock::time_point started;
  std::string output;          // what came through the pipe
  std::string last_call;       // the function under way (the last "P" line)
  std::string last_call_text;  // with its arguments, if the child said
  bool killed = false;
  std::string stderr_path;
};

struct Finding {
  long count = 0;
  std::vector<std::uint64_t> seeds;  // the first few
  std::string example;
};

struct Totals {
  long sequences = 0, calls = 0, crashes = 0, hangs = 0, mismatches = 0;
  long mismatch_sequences = 0;
  std::map<std::string, Finding> by_key;         // mismatches, by what went wrong
  std::map<std::string, Finding> suspicious;     // by kind
  std::map<std::string, Finding> crash_reasons;  // crashes and hangs, by how they ended
  CallCounts counts{};
  std::vector<std::pair<double, std::uint64_t>> slowest;  // (seconds, seed), the 5 longest
};

void noteDuration(Totals& totals, double seconds, std::uint64_t seed) {
  totals.slowest.emplace_back(seconds, seed);
  std::sort(totals.slowest.rbegin(), totals.slowest.rend());
  if (totals.slowest.size() > 5) totals.slowest.pop_back();
}

void add(std::map<std::string, Finding>& findings, const std::string& key, std::uint64_t seed,
         const std::string& example) {
  Finding& f = findings[key];
  if (f.count++ == 0) f.example = example;
  if (f.seeds.size() < 10 && (f.seeds.empty() || f.seeds.back() != seed)) f.seeds.push_back(seed);
}

// The child: runs the sequence, writes the report to fd, exits (normally, so that the leak
// checker runs at exit).
[[noreturn]] void runChild(const Context& context, const RunOptions& options, std::uint64_t seed,
                           int fd, const std::string& stderr_path) {
  signal(SIGINT, SIG_DFL);
  const int err = open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (err >= 0) {
    dup2(err, 2);
    close(err);
  }
  if (!context.verbose) {
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) dup2(null, 1), close(null);
  }
  rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  if (options.memory_limit > 0) {
    rlimit memory{options.memory_limit, options.memory_limit};
    setrlimit(RLIMIT_AS, &memory);
  }
  if (context.verbose) std::printf("sequence %llu\n", static_cast<unsigned long long>(seed));
  Report report(fd);
  bool clean = true;
  try {
    clean = runSequence(context, seed, report);
  } catch (const std::exception& e) {
    // In a C master this would have been std::terminate.
    std::fprintf(stderr, "vh_fmi_fuzzer: an exception escaped an FMI function: %s\n", e.what());
    _exit(70);
  } catch (...) {
    std::fprintf(stderr, "vh_fmi_fuzzer: an exception escaped an FMI function\n");
    _exit(70);
  }
  std::fflush(stdout);
  if (!clean) _exit(0);  // after fmi2Fatal nothing may be called, not even to free
  std::exit(0);
}

std::string describeStatus(int status, bool killed, bool reported) {
  if (killed) return "hang (killed after the time limit)";
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return std::string("crash: signal ") + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return "crash: exit code " + std::to_string(WEXITSTATUS(status));
  if (!reported) return "crash: exited without a report";
  return "";
}

bool fileMentions(const std::string& path, const char* text) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.find(text) != std::string::npos) return true;
  return false;
}

void collect(Child& child, int status, Totals& totals, std::ofstream& findings) {
  ++totals.sequences;
  bool reported = false, failed = false;
  long mismatches = 0;
  std::istringstream lines(child.output);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.size() < 2) continue;
    if (line[0] == 'P') {
      const std::string body = line.substr(2);
      const std::size_t tab = body.find('\t');
      child.last_call = body.substr(0, tab);
      child.last_call_text = tab == std::string::npos ? "" : body.substr(tab + 1);
      continue;
    }
    const std::string body = line.substr(2);
    const std::size_t tab = body.find('\t');
    const std::string key = body.substr(0, tab);
    const std::string detail = tab == std::string::npos ? "" : body.substr(tab + 1);
    if (line[0] == 'K') {
      int f = -1, s = -1;
      long n = 0;
      if (std::sscanf(body.c_str(), "%d %d %ld", &f, &s, &n) == 3 && f >= 0 &&
          f < static_cast<int>(Fn::kCount) && s >= 0 && s < 6)
        totals.counts[f][s] += n;
    } else if (line[0] == 'C') {
      reported = true;
      totals.calls += std::atol(body.c_str());
    } else if (line[0] == 'M') {
      ++mismatches;
      add(totals.by_key, key, child.seed, detail);
      findings << child.seed << " mismatch " << key << " | " << detail << "\n";
    } else if (line[0] == 'S') {
      add(totals.suspicious, key, child.seed, detail);
      findings << child.seed << " suspicious " << key << " | " << detail << "\n";
    }
  }
  if (mismatches > 0) {
    totals.mismatches += mismatches;
    ++totals.mismatch_sequences;
    failed = true;
  }
  std::string how = describeStatus(status, child.killed, reported);
  if (!how.empty()) {
    failed = true;
    if (child.killed)
      ++totals.hangs;
    else
      ++totals.crashes;
    if (!child.last_call.empty() && !fileMentions(child.stderr_path, "LeakSanitizer"))
      how += " in " + child.last_call;
    if (fileMentions(child.stderr_path, "an exception escaped"))
      how += " (an exception escaped)";
    else if (fileMentions(child.stderr_path, "LeakSanitizer"))
      how += " (LeakSanitizer)";
    else if (fileMentions(child.stderr_path, "AddressSanitizer"))
      how += " (AddressSanitizer)";
    else if (fileMentions(child.stderr_path, "runtime error"))
      how += " (UndefinedBehaviorSanitizer)";
    add(totals.crash_reasons, how, child.seed,
        (child.last_call_text.empty() ? "" : child.last_call_text + "; ") + "stderr " +
            child.stderr_path);
    findings << child.seed << " " << how << " | stderr: " << child.stderr_path << "\n";
  }
  findings.flush();
  if (!failed) std::remove(child.stderr_path.c_str());
}

void printFindings(const char* title, const std::map<std::string, Finding>& findings,
                   const RunOptions& options) {
  if (findings.empty()) return;
  std::printf("\n%s:\n", title);
  for (const auto& [key, f] : findings) {
    std::printf("  %ldx %s\n", f.count, key.c_str());
    std::printf("      e.g. %s\n", f.example.substr(0, 400).c_str());
    std::printf("      seeds:");
    for (std::uint64_t seed : f.seeds) std::printf(" %llu", static_cast<unsigned long long>(seed));
    std::printf("\n      replay: %s --seed %llu --verbose\n", options.replay.c_str(),
                static_cast<unsigned long long>(f.seeds.front()));
  }
}

void printCounts(const CallCounts& counts) {
  std::printf("\ncalls by function and status (OK Warning Discard Error Fatal Pending):\n");
  for (int f = 0; f < static_cast<int>(Fn::kCount); ++f) {
    long total = 0;
    for (long n : counts[f]) total += n;
    if (total == 0) continue;
    std::printf("  %-36s", fnName(static_cast<Fn>(f)));
    for (long n : counts[f]) std::printf(" %8ld", n);
    std::printf("\n");
  }
}

}  // namespace

int runSequences(const Context& context, const RunOptions& options) {
  signal(SIGINT, onInterrupt);
  signal(SIGTERM, onInterrupt);
  signal(SIGPIPE, SIG_IGN);
  const auto started = Clock::now();
  Totals totals;
  std::ofstream findings(options.out_directory + "/findings.txt");
  std::vector<Child> running;
  std::uint64_t next = options.seed;
  const std::uint64_t end = options.seed + static_cast<std::uint64_t>(options.sequences);
  auto last_progress = started;
  while ((next < end && !g_interrupted) || !running.empty()) {
    while (next < end && !g_interrupted && static_cast<int>(running.size()) < options.jobs) {
      int fds[2];
      if (pipe(fds) != 0) {
        std::perror("pipe");
        return 2;
      }
      Child child;
      child.seed = next++;
      child.stderr_path = options.out_directory + "/seed-" + std::to_string(child.seed) + ".stderr";
      std::fflush(stdout);
      const pid_t pid = fork();
      if (pid < 0) {
        std::perror("fork");
        return 2;
      }
      if (pid == 0) {
        close(fds[0]);
        runChild(context, options, child.seed, fds[1], child.stderr_path);
      }
      close(fds[1]);
      child.pid = pid;
      child.fd = fds[0];
      child.started = Clock::now();
      running.push_back(std::move(child));
    }
    std::vector<pollfd> polled;
    for (const Child& c : running) polled.push_back(pollfd{c.fd, POLLIN, 0});
    poll(polled.data(), polled.size(), 50);
    for (std::size_t k = 0; k < running.size();) {
      Child& c = running[k];
      if (c.fd >= 0 && (polled[k].revents & (POLLIN | POLLHUP | POLLERR))) {
        char buffer[4096];
        const ssize_t n = read(c.fd, buffer, sizeof buffer);
        if (n > 0) {
          c.output.append(buffer, static_cast<std::size_t>(n));
        } else {
          close(c.fd);
          c.fd = -1;
        }
      }
      const double age = std::chrono::duration<double>(Clock::now() - c.started).count();
      if (!c.killed && (age > options.timeout || g_interrupted)) {
        kill(c.pid, SIGKILL);
        c.killed = !g_interrupted;
      }
      int status = 0;
      if (c.fd < 0 && waitpid(c.pid, &status, c.killed ? 0 : WNOHANG) == c.pid) {
        if (!c.killed)
          noteDuration(totals, std::chrono::duration<double>(Clock::now() - c.started).count(),
                       c.seed);
        collect(c, status, totals, findings);
        running.erase(running.begin() + static_cast<long>(k));
        polled.erase(polled.begin() + static_cast<long>(k));
        continue;
      }
      ++k;
    }
    if (options.sequences >= 200 &&
        std::chrono::duration<double>(Clock::now() - last_progress).count() > 30.0) {
      last_progress = Clock::now();
      std::fprintf(
          stderr, "[fuzz] %ld/%ld sequences, %ld crashes, %ld hangs, %ld mismatches, %.0f s\n",
          totals.sequences, options.sequences, totals.crashes, totals.hangs, totals.mismatches,
          std::chrono::duration<double>(Clock::now() - started).count());
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - started).count();
  if (!totals.slowest.empty()) {
    std::printf("\nslowest sequences (not killed):");
    for (const auto& [seconds, seed] : totals.slowest)
      std::printf(" %llu (%.1f s)", static_cast<unsigned long long>(seed), seconds);
    std::printf("\n");
  }
  long suspicious_discards = 0, suspicious_other = 0;
  for (const auto& [kind, f] : totals.suspicious)
    (kind == "early-discard" ? suspicious_discards : suspicious_other) += f.count;
  if (options.statistics) printCounts(totals.counts);
  printFindings("crashes and hangs", totals.crash_reasons, options);
  printFindings("status mismatches", totals.by_key, options);
  printFindings("suspicious (not failures)", totals.suspicious, options);
  std::printf(
      "\nseeds %llu..%llu%s\n"
      "sequences: %ld\ncalls: %ld\ncrashes: %ld\nhangs: %ld\nstatus mismatches: %ld (in %ld "
      "sequences)\nsuspicious discards: %ld\nother suspicious: %ld\nwall time: %.1f s (%.1f "
      "sequences/s)\n",
      static_cast<unsigned long long>(options.seed),
      static_cast<unsigned long long>(options.seed + totals.sequences - 1),
      g_interrupted ? " (interrupted)" : "", totals.sequences, totals.calls, totals.crashes,
      totals.hangs, totals.mismatches, totals.mismatch_sequences, suspicious_discards,
      suspicious_other, wall, totals.sequences / std::max(wall, 1e-9));
  if (totals.crashes + totals.hangs + totals.mismatches > 0)
    std::printf("findings: %s/findings.txt\n", options.out_directory.c_str());
  const bool failed = totals.crashes + totals.hangs + totals.mismatches > 0 || g_interrupted;
  return failed ? 1 : 0;
}

}  // namespace vh::fuzz
