#pragma once
// The progress bar of the long commands (analyze, evaluate, render skeleton --frames), drawn
// on stderr only when stderr is a terminal: a pipe, a log file or a test sees no carriage
// returns, only the command's usual lines.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace stepgraph::cli {

class TerminalProgress {
 public:
  /// `label` names what is counted ("analysing", "rendering frames").
  explicit TerminalProgress(std::string label)
      : label_(std::move(label)), enabled_(::isatty(STDERR_FILENO) == 1) {}
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;
  ~TerminalProgress() { finish(); }

  /// Draws `done` of `total` with the time so far. Safe from worker threads; redraws at most
  /// ten times a second (and always at the end), so a fast loop does not spend its time on the
  /// terminal.
  void update(long long done, long long total) {
    if (!enabled_ || total <= 0) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && done < total && now - lastDraw_ < std::chrono::milliseconds(100)) return;
    lastDraw_ = now;
    drawn_ = true;
    constexpr long long kWidth = 30;
    const long long filled = std::min(kWidth, done * kWidth / total);
    const std::string bar = std::string(static_cast<size_t>(filled), '#') +
                            std::string(static_cast<size_t>(kWidth - filled), '.');
    const double elapsedS = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "\r%s [%s] %lld/%lld  %.1f s", label_.c_str(), bar.c_str(), done, total,
                 elapsedS);
    std::fflush(stderr);
  }

  /// Erases the bar (once drawn), so that what is printed next has the line to itself.
  void finish() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (drawn_) {
      std::fprintf(stderr, "\r\033[K");
      std::fflush(stderr);
    }
    drawn_ = false;
  }

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point lastDraw_{};
};

}  // namespace stepgraph::cli
