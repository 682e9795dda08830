#pragma once
// The front end (stepgraph_frontend): what `stepgraph` and the renderer it runs for `stepgraph
// render` (stepgraph-render, gui/render/) share, so that a render command line reads the same
// whichever executable parses it: the descriptions --help prints, the exit code of a command line
// CLI11 rejects, the input limits (--limit, --list-limits) and the last-resort handler that turns
// any exception that escapes a command into exit 1 with the file being processed, never an abort.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "stepgraph/analytics/AnalysisOptionTable.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/analytics/UpAxis.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/SafeText.h"

namespace stepgraph::cli {

namespace detail {
inline std::string& currentFileStorage() {
  static std::string file;
  return file;
}
}  // namespace detail

/// The input (or output) a command is working on, named by the last-resort handler if an
/// exception escapes the command's own error handling. Set it from the main thread.
inline void setCurrentFile(std::string file) {
  detail::currentFileStorage() = std::move(file);
}

/// Last resort: whatever escaped the commands' own handlers (a bug, an allocation failure) is
/// reported with the file being processed; the caller exits 1 (a data error), never aborts.
inline void reportLastResort(const char* what) {
  const std::string& file = detail::currentFileStorage();
  std::cerr << "stepgraph: internal error" << (file.empty() ? "" : " while processing ")
            << io::printable(file) << ": " << io::printable(what ? what : "unknown exception")
            << "\n";
}

/// std::terminate's replacement: exceptions that escape a worker thread end here (std::thread
/// calls std::terminate), reported like the others, exit 1.
[[noreturn]] inline void terminateHandler() {
  std::string text = "unknown exception";
  if (const std::exception_ptr e = std::current_exception()) {
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& ex) {
      text = ex.what();
    } catch (...) {
    }
  }
  reportLastResort(text.c_str());
  std::cerr.flush();
  std::_Exit(1);
}

/// A numeric option's range as --help prints it and as its error says it: "> 0", "in [1, 40]",
/// "any" (bounds at or beyond +-1e299 are no bounds; numbers in their shortest form, never the
/// 300 digits of std::to_string(1e300)).
inline std::string rangeText(double min, double max, bool minOpen = false) {
  OptionSpec spec;
  spec.type = OptionType::Number;
  spec.min = min;
  spec.max = max;
  spec.minOpen = minOpen;
  const std::string text = spec.rangeText();
  return text.empty() ? "any" : text;
}

/// Numeric option checks that, unlike CLI::PositiveNumber and CLI::Range, refuse NaN and
/// infinity (every comparison with NaN is false, so those validators let it through).
/// `minOpen`: the minimum itself is refused (a positive number: finiteNumber(0, kUnbounded, true)).
inline constexpr double kUnbounded = 1e300;
inline CLI::Validator finiteNumber(double min, double max, bool minOpen = false) {
  const std::string range = rangeText(min, max, minOpen);
  return CLI::Validator(
      [min, max, minOpen, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
          return "expected a finite number, got '" + text + "'";
        }
        if (v < min || v > max || (minOpen && v == min)) {
          return "expected a number " + range + ", got " + text;
        }
        return {};
      },
      "FINITE " + range);
}

/// A whole number of at least `min` (frames, counts), as people read it: "INT >= 0".
inline CLI::Validator wholeNumber(int min = 0) {
  return CLI::Validator(
      [min](std::string& text) -> std::string {
        char* end = nullptr;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || end != text.c_str() + text.size() || v < min ||
            v > std::numeric_limits<int>::max()) {
          return "expected a whole number >= " + std::to_string(min) + ", got '" + text + "'";
        }
        return {};
      },
      ">= " + std::to_string(min));
}

/// --up AXIS: x, y, z, -x, -y, -z (any case, an optional +), or auto (detect from the data).
/// Sets `up` (nullopt for auto).
inline CLI::Option* addUpOption(CLI::App* cmd, std::optional<UpDirection>& up,
                                const std::string& what) {
  return cmd
      ->add_option_function<std::string>(
          "--up",
          [&up](const std::string& text) {
            if (toLower(text) == "auto") {
              up.reset();
              return;
            }
            up = parseUpDirection(text);
          },
          what)
      ->type_name("x|y|z|-x|-y|-z|auto")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            if (toLower(text) == "auto" || parseUpDirection(text)) return {};
            return "expected x, y, z, -x, -y, -z or auto, got '" + text + "'";
          },
          "AXIS"));
}

/// The keys of the limits given with --limit in this run ("frames", ...): they win over a config
/// file's "limits" section (AnalysisFlags.h).
inline std::vector<std::string>& commandLineLimitKeys() {
  static std::vector<std::string> keys;
  return keys;
}

/// --limit KEY=VALUE (repeatable), --list-limits and the file policy's flags
/// (--write-through-foreign-links, --allow-outside-manifest) on `app`, which they also follow to
/// its subcommands (stepgraph analyze ... --limit frames=2000000). Each is in force as soon as
/// its option is parsed, before any subcommand runs (docs/reliability.md).
inline void addLimitOptions(CLI::App& app) {
  app.fallthrough();
  auto limits = std::make_shared<Limits>();
  app.add_option_function<std::vector<std::string>>(
         "--limit",
         [limits](const std::vector<std::string>& assignments) {
           for (const std::string& a : assignments) {
             try {
               setLimitAssignment(*limits, a);
               commandLineLimitKeys().push_back(a.substr(0, a.find('=')));
             } catch (const std::invalid_argument& e) {
               throw CLI::ValidationError("--limit", e.what());
             }
           }
           setLimits(*limits);
         },
         "Raise (or lower) an input limit for this run, KEY=VALUE, repeatable; "
         "--list-limits shows them (docs/reliability.md)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);  // one KEY=VALUE per --limit: the next word is a file
  app.add_flag("--list-limits",
               "Print the input limits (key, default, what each bounds) as Markdown and exit");
  // The run's file policy (io/AtomicFile.h), set as soon as parsed, like the limits.
  app.add_flag_callback(
      "--write-through-foreign-links",
      [] {
        io::FilePolicy policy = io::filePolicy();
        policy.writeThroughForeignLinks = true;
        io::setFilePolicy(policy);
      },
      "Write through symbolic links in output paths that another user owns (refused by default: "
      "docs/reliability.md)");
  app.add_flag_callback(
      "--allow-outside-manifest",
      [] {
        io::FilePolicy policy = io::filePolicy();
        policy.readOutsideManifestFolder = true;
        io::setFilePolicy(policy);
      },
      "Read manifest rows that name files outside the manifest's folder (../x.bvh, absolute "
      "paths; refused by default: docs/reliability.md)");
}

inline constexpr const char* kStepgraphDescription =
    "stepgraph: step-based analysis and synthesis of locomotion transitions";
inline constexpr const char* kRenderDescription =
    "Render figures (PNG, TIFF, SVG, PDF, EPS), multi-panel grids and skeleton frames";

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

/// Optimal string alignment distance: Levenshtein with a swap of two neighbours as one edit, so
/// that `--otu` is one edit from `--out`.
inline std::size_t typoDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

/// The commands of `app`, one a line with what each does, as bare `stepgraph` lists them.
inline std::string commandList(CLI::App& app) {
  std::string out;
  std::size_t width = 0;
  const std::vector<CLI::App*> subs = app.get_subcommands([](CLI::App*) { return true; });
  for (const CLI::App* sub : subs) width = std::max(width, sub->get_name().size());
  for (const CLI::App* sub : subs) {
    out += "  " + sub->get_name() + std::string(width + 2 - sub->get_name().size(), ' ') +
           sub->get_description() + "\n";
  }
  return out;
}

/// The command the words of a command line choose (`app` itself, `annotate`, `annotate check`):
/// the same walk as unknownSubcommandMessage's, stopping at the first word that is no command.
inline CLI::App* chosenCommand(CLI::App& app, int argc, char** argv, std::string* path = nullptr) {
  CLI::App* current = &app;
  if (path) *path = app.get_name();
  for (int i = 1; i < argc; ++i) {
    const std::string_view word = argv[i];
    if (word == "--") break;
    if (word == "--limit") {
      ++i;
      continue;
    }
    if (!word.empty() && word[0] == '-') continue;
    CLI::App* chosen = nullptr;
    for (CLI::App* sub : current->get_subcommands([](CLI::App*) { return true; })) {
      if (sub->check_name(std::string(word))) chosen = sub;
    }
    if (chosen == nullptr) break;
    current = chosen;
    if (path) *path += " " + chosen->get_name();
    if (chosen->get_prefix_command()) break;
  }
  return current;
}

/// The message for a command line that names a command which needs one of its own and gives
/// none (bare `stepgraph`, `stepgraph annotate`), or "": the commands, each with what it does.
/// CLI11 alone answers "A subcommand is required" and lists nothing.
inline std::string missingSubcommandMessage(CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view word = argv[i];
    if (word == "--help" || word == "-h" || word == "--version") return {};
  }
  std::string path;
  CLI::App* current = chosenCommand(app, argc, argv, &path);
  if (current->get_require_subcommand_min() == 0 || current->get_prefix_command()) return {};
  for (int i = 1; i < argc; ++i) {
    for (CLI::App* sub : current->get_subcommands([](CLI::App*) { return true; })) {
      if (sub->check_name(argv[i])) return {};
    }
  }
  std::string message = current->get_description();
  if (!message.empty()) message += "\n";
  return message + "Usage: " + path + " COMMAND [OPTIONS]; " + path +
         " COMMAND --help for one command's options\nCommands:\n" + commandList(*current);
}

/// The message for a long option the chosen command does not know when one it knows is near
/// ("stepgraph synth: unknown option '--otu'; did you mean '--out'?"), or "". Checked before
/// CLI11 parses, which would first report a missing required option and never the typo. Near:
/// a prefix, or at most a third of the letters away (a swap of two neighbours is one edit), of
/// a long option of the command or of the levels above it (the limits fall through).
inline std::string unknownOptionMessage(CLI::App& app, int argc, char** argv) {
  std::string path;
  CLI::App* command = chosenCommand(app, argc, argv, &path);
  if (command->get_prefix_command()) return {};
  std::vector<std::string> names;
  for (CLI::App* level = command; level != nullptr; level = level->get_parent()) {
    for (const CLI::Option* opt : level->get_options()) {
      for (const std::string& l : opt->get_lnames()) names.push_back("--" + l);
    }
  }
  for (int i = 1; i < argc; ++i) {
    std::string word = argv[i];
    if (word == "--") break;
    if (word.size() < 3 || word.compare(0, 2, "--") != 0) continue;
    word = word.substr(0, word.find('='));
    if (std::find(names.begin(), names.end(), word) != names.end()) continue;
    std::string nearest;
    std::size_t best = std::string::npos;
    for (const std::string& name : names) {
      const bool prefix = name.rfind(word, 0) == 0;
      const std::size_t d = prefix ? 0 : typoDistance(word.substr(2), name.substr(2));
      if (d < best && (prefix || d * 3 <= name.size() - 2)) {
        best = d;
        nearest = name;
      }
    }
    if (!nearest.empty()) {
      return path + ": unknown option '" + word + "'; did you mean '" + nearest + "'? (" + path +
             " --help lists the options)";
    }
  }
  return {};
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
    if (word == "--limit") {  // its KEY=VALUE is no command
      ++i;
      continue;
    }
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
/// code: the callback's `exitCode`, 0 after --help, --version or --list-limits, 2 for a usage
/// error, 1 when an exception escaped the command (reportLastResort). Call addLimitOptions
/// first.
inline int parseAndRun(CLI::App& app, int argc, char** argv, const int& exitCode) {
  std::set_terminate(terminateHandler);
  if (argc > 0) app.name(std::filesystem::path(argv[0]).filename().string());
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "--") break;
    if (std::string_view(argv[i]) == "--list-limits") {
      std::cout << limitsMarkdown();
      return 0;
    }
  }
  if (const std::string unknown = unknownSubcommandMessage(app, argc, argv); !unknown.empty()) {
    std::cerr << unknown << "\n";
    return 2;
  }
  if (const std::string missing = missingSubcommandMessage(app, argc, argv); !missing.empty()) {
    std::cerr << missing;
    return 2;
  }
  if (const std::string unknown = unknownOptionMessage(app, argc, argv); !unknown.empty()) {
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
  } catch (const std::bad_alloc&) {
    reportLastResort("out of memory (std::bad_alloc)");
    return 1;
  } catch (const std::exception& e) {
    reportLastResort(e.what());
    return 1;
  } catch (...) {
    reportLastResort(nullptr);
    return 1;
  }
  return exitCode;
}

}  // namespace stepgraph::cli
