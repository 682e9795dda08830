// Whole-process benchmarks: a command run as a child process, its wall time measured around
// posix_spawn .. wait4 and its CPU time (user + system) taken from the child's own rusage, so that
// start-up, dynamic linking, reading, writing and exit are all counted, as a user running the
// command pays them. The benchmarks put these beside their in-process counterparts (the same work
// through the library) so that both are measured in the same run.
#pragma once

#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace stepgraph::bench {

struct ProcessTimes {
  double wallS = 0.0;
  double cpuS = 0.0;  ///< user + system of the child
  int exitCode = -1;  ///< -1: not started or killed by a signal
};

inline double seconds(const timeval& t) {
  return t.tv_sec + t.tv_usec * 1e-6;
}

// Runs argv[0] (a path, or a name found on PATH) with the other arguments, stdout and stderr
// to /dev/null (or stdout to `stdoutPath` when it is given), and waits for it.
inline ProcessTimes runProcess(const std::vector<std::string>& argv,
                               const std::string& stdoutPath = {}) {
  ProcessTimes times;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO,
                                   stdoutPath.empty() ? "/dev/null" : stdoutPath.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return times;
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return times;
  times.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  times.cpuS = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  times.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return times;
}

// One benchmark iteration per run: the iteration's time is the child's wall time (register
// with UseManualTime), and a counter gives its CPU milliseconds, averaged over the iterations.
// (No peak RSS: a spawned child's ru_maxrss starts from the parent's at exec, the benchmark's own
// tens of MiB; tools/scale-curve.sh takes it from /usr/bin/time.) Returns false (and marks the
// benchmark failed) when the command does not exit 0.
class ProcessBenchmark {
 public:
  explicit ProcessBenchmark(benchmark::State& state) : state_(state) {}
  bool run(const std::vector<std::string>& argv, const std::string& stdoutPath = {}) {
    const ProcessTimes t = runProcess(argv, stdoutPath);
    if (t.exitCode != 0) {
      state_.SkipWithError((argv[0] + " exited with " + std::to_string(t.exitCode)).c_str());
      return false;
    }
    state_.SetIterationTime(t.wallS);
    cpuS_ += t.cpuS;
    ++runs_;
    return true;
  }
  ~ProcessBenchmark() {
    if (runs_ == 0) return;
    state_.counters["child_cpu_ms"] = 1e3 * cpuS_ / runs_;
  }

 private:
  benchmark::State& state_;
  double cpuS_ = 0.0;
  int runs_ = 0;
};

// The `stepgraph` executable: $STEPGRAPH_CLI, else the one built beside the benchmarks.
inline std::string stepgraphCli() {
  const char* env = std::getenv("STEPGRAPH_CLI");
  if (env && *env) return env;
#ifdef STEPGRAPH_DEFAULT_CLI
  return STEPGRAPH_DEFAULT_CLI;
#else
  return {};
#endif
}

inline bool haveCli(benchmark::State& state) {
  const std::string cli = stepgraphCli();
  if (cli.empty() || ::access(cli.c_str(), X_OK) != 0) {
    state.SkipWithError(
        "no stepgraph executable (build the target stepgraph or set STEPGRAPH_CLI)");
    return false;
  }
  return true;
}

}  // namespace stepgraph::bench
