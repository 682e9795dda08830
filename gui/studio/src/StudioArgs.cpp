#include "StudioArgs.h"

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "stepgraph/frontend/AnalysisFlags.h"
#include "stepgraph/frontend/FrontEnd.h"
#include "stepgraph/frontend/TableOptions.h"

namespace stepgraph::studio {

bool parseTransition(const QString& text, QString& origin, QString& target) {
  const QStringList parts = text.split(QLatin1Char('>'));
  if (parts.size() != 2 || parts[0].trimmed().isEmpty() || parts[1].trimmed().isEmpty())
    return false;
  origin = parts[0].trimmed();
  target = parts[1].trimmed();
  return true;
}

namespace {

std::optional<SynthRequest> parseSynth(const QString& text, QString& error) {
  const QStringList parts = text.split(QLatin1Char(':'));
  SynthRequest request;
  if (parts.isEmpty() || !parseTransition(parts[0], request.origin, request.target)) {
    error = QStringLiteral("--synthesize expects ORIGIN>TARGET[:V_FROM:V_TO[:PROFILE]], got '%1'")
                .arg(text);
    return std::nullopt;
  }
  auto number = [&](int index, std::optional<double>& out) {
    if (parts.size() <= index || parts[index].isEmpty()) return true;
    bool ok = false;
    const double value = parts[index].toDouble(&ok);
    if (!ok) {
      error = QStringLiteral("--synthesize: '%1' is not a velocity in m/s").arg(parts[index]);
      return false;
    }
    out = value;
    return true;
  };
  if (!number(1, request.vFromMps) || !number(2, request.vToMps)) return std::nullopt;
  if (parts.size() > 3) request.profile = parts[3];
  if (parts.size() > 4) {
    error = QStringLiteral("--synthesize: too many fields in '%1'").arg(text);
    return std::nullopt;
  }
  return request;
}

}  // namespace

ParsedArgs parseStudioArgs(const QStringList& arguments) {
  ParsedArgs parsed;
  CLI::App app(
      "stepgraph-studio: load captures participant by participant, check every step, see the "
      "transition graphs form and preview synthesised transitions.",
      "stepgraph-studio");
  app.set_help_flag("-h,--help", "Show this help");
  app.footer(
      "Without an X display the studio exits with code 2; run headless under\n"
      "  xvfb-run -a -s \"-screen 0 1280x1024x24\" stepgraph-studio ...");
  bool version = false;
  app.add_flag("--version", version, "Show the version");

  std::vector<std::string> inputs;
  app.add_option("inputs", inputs, "A MANIFEST.tsv, a folder of .bvh/.amc files, or motion files")
      ->type_name("MANIFEST|FOLDER|FILES");
  // The command line's own flags where the studio does what a command does: the analysis config
  // of every command that analyses, the view rows of the option table that `stepgraph render`
  // binds too (one key, help, range and error for both).
  cli::AnalysisFlags analysis;
  cli::addAnalysisFlags(&app, analysis, cli::kConfigFlag,
                        ", applied before loading as File > Load Analysis Config... does");
  std::string mirrors, panels;
  int frame = 0;
  CLI::Option* mirrorsOption = cli::addTableOption(
      &app, "view.mirrors", mirrors,
      "Mirrored copies in both charts: merge (folded into their captures, the default), show "
      "or hide");
  // --bars is the studio's older spelling of the table's --panels.
  CLI::Option* panelsOption = cli::addTableOption(
      &app, "view.panels", panels, "Step bars panels: before alignment, after, or both", "--bars");
  CLI::Option* frameOption = cli::addTableOption(
      &app, "view.frame", frame,
      "Show frame N of the selected take (or the synthesis), counted on the studio's timeline "
      "as `stepgraph render skeleton --frame` counts: analysis frames, 60 per second, the "
      "leading T-pose frames skipped");

  std::string annotations, screenshot, size, select, take, follow, synth, raise;
  bool noAnnotations = false, besideNearest = false, noSettings = false, outside = false;
  int timeoutS = 300;
  app.add_option("--annotations", annotations,
                 "Annotations file (docs/annotations.md) instead of annotations.json beside the "
                 "manifest");
  app.add_flag("--no-annotations", noAnnotations, "Ignore annotations.json beside the manifest");
  app.add_option("--screenshot", screenshot,
                 "Load, wait for the analysis, grab the main window to FILE.png and exit")
      ->type_name("FILE.png");
  app.add_option("--size", size, "Window size, 320x240 to 8192x8192, e.g. 1280x800")
      ->type_name("WxH");
  app.add_option("--select", select, "Select a transition")->type_name("ORIGIN>TARGET");
  app.add_option("--take", take,
                 "Select a take (manifest file value; #mirror for the mirrored copy)")
      ->type_name("NAME");
  app.add_option("--follow", follow, "Camera follows the root: on or off")
      ->type_name("on|off")
      ->check(CLI::IsMember({"on", "off"}).description(""));
  app.add_option("--synthesize", synth, "Run a synthesis, e.g. walk>run:1.2:3.8:endpoint")
      ->type_name("ORIGIN>TARGET[:V_FROM:V_TO[:PROFILE]]");
  app.add_flag("--beside-nearest", besideNearest,
               "Show the nearest real take beside the synthesis");
  app.add_option("--show", raise, "Bring a panel to the front")
      ->type_name("session|bars|band|synthesis|gait")
      ->check(CLI::IsMember({"session", "bars", "band", "synthesis", "gait"}).description(""));
  app.add_flag("--no-settings", noSettings, "Neither read nor write saved layout and settings");
  app.add_option("--timeout", timeoutS, "Give up a --screenshot after S seconds (default 300)")
      ->type_name("S")
      ->check(cli::wholeNumber(1));
  app.add_flag("--allow-outside-manifest", outside,
               "Read manifest rows that name files outside the manifest's folder (refused by "
               "default, docs/reliability.md)");

  auto fail = [&](const std::string& message) {
    parsed.exit = true;
    parsed.exitCode = 2;
    parsed.message =
        QString::fromStdString(message) + QStringLiteral("\nTry 'stepgraph-studio --help'.");
    return parsed;
  };
  // CLI11 reads the words last first; the program's name is not one of them.
  std::vector<std::string> words;
  for (int i = arguments.size() - 1; i >= 1; --i) words.push_back(arguments[i].toStdString());
  try {
    app.parse(words);
  } catch (const CLI::CallForHelp&) {
    parsed.exit = true;
    parsed.message = QString::fromStdString(app.help());
    return parsed;
  } catch (const CLI::ParseError& e) {
    return fail(e.what());
  }
  if (version) {
    parsed.exit = true;
    parsed.message = QStringLiteral("stepgraph-studio " STEPGRAPH_VERSION);
    return parsed;
  }

  StudioArgs& args = parsed.args;
  for (const std::string& input : inputs) args.inputs << QString::fromStdString(input);
  args.configPath = QString::fromStdString(analysis.config);
  args.annotationsPath = QString::fromStdString(annotations);
  args.noAnnotations = noAnnotations;
  args.allowOutsideManifest = outside;
  if (!args.annotationsPath.isEmpty() && args.noAnnotations)
    return fail("--annotations and --no-annotations exclude each other");
  args.screenshotPath = QString::fromStdString(screenshot);
  if (app.count("--screenshot") &&
      !args.screenshotPath.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive))
    return fail("--screenshot '" + screenshot + "': the studio writes PNG only (supported: .png)");
  if (app.count("--size")) {
    const QStringList wh = QString::fromStdString(size).split(QLatin1Char('x'));
    bool okW = false, okH = false;
    const int w = wh.size() == 2 ? wh[0].toInt(&okW) : 0;
    const int h = wh.size() == 2 ? wh[1].toInt(&okH) : 0;
    if (!okW || !okH || w < 320 || h < 240 || w > 8192 || h > 8192)
      return fail("--size expects WxH between 320x240 and 8192x8192, got '" + size + "'");
    args.windowSize = QSize(w, h);
  }
  args.select = QString::fromStdString(select);
  if (!args.select.isEmpty()) {
    QString o, t;
    if (!parseTransition(args.select, o, t))
      return fail("--select expects ORIGIN>TARGET, got '" + select + "'");
  }
  // Read back from its spelling once, here; the studio passes the TakeRef from now on.
  if (app.count("--take")) args.take = TakeRef::fromName(take);
  if (frameOption->count()) args.frame = frame;
  // Unset, the panels stay as the studio last showed them (the table's default is render's).
  if (panelsOption->count()) args.barsMode = QString::fromStdString(panels);
  if (mirrorsOption->count()) args.mirrors = views::mirrorModeFromName(mirrors);
  args.follow = QString::fromStdString(follow);
  if (app.count("--synthesize")) {
    QString error;
    args.synth = parseSynth(QString::fromStdString(synth), error);
    if (!args.synth) return fail(error.toStdString());
  }
  args.besideNearest = besideNearest;
  args.raiseDock = QString::fromStdString(raise);
  // Screenshots must not depend on (or disturb) the user's saved layout.
  args.noSettings = noSettings || !args.screenshotPath.isEmpty();
  args.timeoutS = timeoutS;
  if (!args.screenshotPath.isEmpty() && args.inputs.isEmpty())
    return fail("--screenshot needs a session to load (MANIFEST, FOLDER or FILES)");
  return parsed;
}

}  // namespace stepgraph::studio
