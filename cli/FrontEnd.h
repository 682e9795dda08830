#pragma once
// What `stepgraph` and the renderer it runs for `stepgraph render` (stepgraph-render,
// gui/render/) share, so that a render command line reads the same whichever executable parses
// it: the descriptions --help prints and the exit code of a command line CLI11 rejects.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

namespace stepgraph::cli {

inline constexpr const char* kStepgraphDescription =
    "stepgraph: step-based analysis and synthesis of locomotion transitions";
inline constexpr const char* kRenderDescription =
    "Render figures (PNG, SVG, PDF) and skeleton frames";

/// Levenshtein distance, for "did you mean": a typo is one or two edits from the command.
inline std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The message for a subcommand name the command line gives but `app` (or the subcommand the
/// line has reached) does not know, or "" when every name is known. CLI11 alone would answer
/// "A subcommand is required", which hides the typo; this names it, suggests the nearest
/// command (a prefix or at most a third of its letters away) and lists the commands.
inline std::string unknownSubcommandMessage(CLI::App& app, int argc, char** argv) {
  CLI::App* current = &app;
  std::string path = app.get_name();
  for (int i = 1; i < argc; ++i) {
    const std::string_view word = argv[i];
    if (word == "--") break;
    if (!word.empty() && word[0] == '-') continue;  // --help, --version: flags of this level
    const std::vector<CLI::App*> subs = current->get_subcommands([](CLI::App*) { return true; });
    if (subs.empty()) break;  // a leaf command: the rest are its own arguments
    CLI::App* chosen = nullptr;
    for (CLI::App* sub : subs) {
      if (sub->check_name(std::string(word))) chosen = sub;
    }
    if (chosen != nullptr) {
      current = chosen;
      path += " " + chosen->get_name();
      if (chosen->get_prefix_command()) break;  // `stepgraph render` parses its own
      continue;
    }
    std::string nearest, names;
    std::size_t best = std::string::npos;
    for (CLI::App* sub : subs) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      std::vector<std::string> spellings = sub->get_aliases();
      spellings.push_back(sub->get_name());
      for (const std::string& spelling : spellings) {
        const bool prefix = spelling.rfind(std::string(word), 0) == 0;
        const std::size_t d = prefix ? 0 : editDistance(word, spelling);
        if (d < best && (prefix || d * 3 <= spelling.size())) {
          best = d;
          nearest = sub->get_name();
        }
      }
    }
    std::string message = path + ": unknown command '" + std::string(word) + "'";
    if (!nearest.empty()) message += "; did you mean '" + nearest + "'?";
    return message + " (commands: " + names + "; " + path + " --help lists them)";
  }
  return {};
}

/// Parses the command line, which runs the chosen subcommand's callback, and returns the exit
/// code: the callback's `exitCode`, 0 after --help or --version, 2 for a usage error.
inline int parseAndRun(CLI::App& app, int argc, char** argv, const int& exitCode) {
  if (argc > 0) app.name(std::filesystem::path(argv[0]).filename().string());
  if (const std::string unknown = unknownSubcommandMessage(app, argc, argv); !unknown.empty()) {
    std::cerr << unknown << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 returns 0 for --help/--version and non-zero for usage errors; we map all usage
    // errors to 2 so scripts can tell them from data errors (1).
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return exitCode;
}

}  // namespace stepgraph::cli
