#pragma once
// Test support (one copy for every suite): runs the real `stepgraph` executable
// (STEPGRAPH_CLI_PATH, or the environment variable of the same name), or any other program, and
// captures its exit code, stdout and stderr.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace stepgraph::test {

struct CliResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

/// The executable: $STEPGRAPH_CLI_PATH, else the compiled-in path (suites that run it define
/// STEPGRAPH_CLI_PATH; one that only runs other programs, runProgram, need not).
inline std::string cliPath() {
  const char* env = std::getenv("STEPGRAPH_CLI_PATH");
#ifdef STEPGRAPH_CLI_PATH
  return (env && *env) ? env : STEPGRAPH_CLI_PATH;
#else
  return (env && *env) ? env : "";
#endif
}

inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs a shell command line (its arguments quoted by the caller, shellQuote), with its stderr
/// folded into `out`: for tests that pipe or redirect, as the user guide's commands do.
inline CliResult runShell(const std::string& command) {
  CliResult result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[65536];
  size_t n = 0;  // fread, not fgets: the output may hold NUL bytes (git ls-files -z)
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

/// Runs `program args...` with the given working folder (empty: the current one).
inline CliResult runProgram(const std::string& program, const std::vector<std::string>& args,
                            const std::filesystem::path& workDir = {}) {
  static int counter = 0;
  const auto errPath =
      std::filesystem::temp_directory_path() /
      ("stepgraph-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".err");
  std::string command;
  if (!workDir.empty()) command += "cd " + shellQuote(workDir.string()) + " && ";
  command += shellQuote(program);
  for (const auto& a : args) command += " " + shellQuote(a);
  command += " 2>" + shellQuote(errPath.string());
  CliResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[65536];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(errPath);
  std::stringstream ss;
  ss << err.rdbuf();
  result.err = ss.str();
  std::error_code ec;
  std::filesystem::remove(errPath, ec);
  return result;
}

/// Runs `stepgraph args...` with the given working folder (empty: the current one).
inline CliResult runCli(const std::vector<std::string>& args,
                        const std::filesystem::path& workDir = {}) {
  return runProgram(cliPath(), args, workDir);
}

}  // namespace stepgraph::test
