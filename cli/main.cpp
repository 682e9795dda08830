// stepgraph: command-line front end. Subcommands live in their own files (Commands.h).
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <new>

#include "Commands.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/SafeText.h"

namespace stepgraph::cli {

namespace {
std::string& currentFileStorage() {
  static std::string file;
  return file;
}

// Last resort: whatever escaped the commands' own handlers (a bug, an allocation failure) is
// reported with the file being processed, and the exit code is 1 (a data error), never an abort.
void reportLastResort(const char* what) {
  const std::string& file = currentFileStorage();
  std::cerr << "stepgraph: internal error" << (file.empty() ? "" : " while processing ")
            << io::printable(file) << ": " << io::printable(what ? what : "unknown exception")
            << "\n";
}

[[noreturn]] void terminateHandler() {
  // Exceptions that escape a worker thread end here (std::thread calls std::terminate).
  const char* what = "unknown exception";
  std::string text;
  if (const std::exception_ptr e = std::current_exception()) {
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& ex) {
      text = ex.what();
      what = text.c_str();
    } catch (...) {
    }
  }
  reportLastResort(what);
  std::cerr.flush();
  std::_Exit(1);
}
}  // namespace

CLI::Validator finiteNumber(double min, double max, bool minOpen) {
  const std::string range =
      std::string(minOpen ? "(" : "[") + std::to_string(min) + ", " + std::to_string(max) + "]";
  return CLI::Validator(
      [min, max, minOpen, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
          return "expected a finite number, got '" + text + "'";
        }
        if (v < min || v > max || (minOpen && v == min)) {
          return "expected a number in " + range + ", got " + text;
        }
        return {};
      },
      "FINITE in " + range);
}

void setCurrentFile(std::string file) {
  currentFileStorage() = std::move(file);
}

}  // namespace stepgraph::cli

int main(int argc, char** argv) {
  std::set_terminate(stepgraph::cli::terminateHandler);
  CLI::App app{"stepgraph: step-based analysis and synthesis of locomotion transitions"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("stepgraph ") + STEPGRAPH_VERSION);
  // Options of the main app may also follow the subcommand (stepgraph analyze ... --limit ...).
  app.fallthrough();
  // Limits are applied as soon as the option is parsed, before any subcommand runs (main-app
  // option callbacks run first in CLI11).
  stepgraph::Limits limits;
  app.add_option_function<std::vector<std::string>>(
         "--limit",
         [&limits](const std::vector<std::string>& assignments) {
           for (const std::string& a : assignments) {
             try {
               stepgraph::setLimitAssignment(limits, a);
             } catch (const std::invalid_argument& e) {
               throw CLI::ValidationError("--limit", e.what());
             }
           }
           stepgraph::setLimits(limits);
         },
         "Raise (or lower) an input limit for this run, KEY=VALUE, repeatable; "
         "--list-limits shows them (docs/reliability.md)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);  // one KEY=VALUE per --limit: the next word is a file
  bool listLimits = false;
  app.add_flag("--list-limits", listLimits,
               "Print the input limits (key, default, what each bounds) as Markdown and exit");
  int exitCode = 0;
  stepgraph::cli::addInspectCommand(app, exitCode);
  stepgraph::cli::addAnalyzeCommand(app, exitCode);
  stepgraph::cli::addSynthCommand(app, exitCode);
  stepgraph::cli::addRenderCommand(app, exitCode);
  stepgraph::cli::addEvaluateCommand(app, exitCode);
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--list-limits") {
      std::cout << stepgraph::limitsMarkdown();
      return 0;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 returns 0 for --help/--version and non-zero for usage errors; we map all usage
    // errors to 2 so scripts can tell them from data errors (1).
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const std::bad_alloc& e) {
    stepgraph::cli::reportLastResort("out of memory (std::bad_alloc)");
    return 1;
  } catch (const std::exception& e) {
    stepgraph::cli::reportLastResort(e.what());
    return 1;
  } catch (...) {
    stepgraph::cli::reportLastResort(nullptr);
    return 1;
  }
  return exitCode;
}
