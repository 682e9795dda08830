#include "StudioArgs.h"

#include <QCommandLineParser>
#include <QCoreApplication>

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
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "stepgraph-studio: load captures participant by participant, check every step, see the "
      "transition graphs form and preview synthesised transitions."));
  parser.addPositionalArgument(QStringLiteral("inputs"),
                               QStringLiteral("A MANIFEST.tsv, a folder, or motion files."),
                               QStringLiteral("[MANIFEST|FOLDER|FILES...]"));
  const QCommandLineOption help(QStringList{"h", "help"}, "Show this help.");
  const QCommandLineOption version(QStringList{"version"}, "Show the version.");
  const QCommandLineOption screenshot(
      "screenshot", "Load, wait for the analysis, grab the main window to FILE.png and exit.",
      "FILE.png");
  const QCommandLineOption config("config", "Analysis config (JSON, docs/config.md).", "FILE");
  const QCommandLineOption annotations(
      "annotations",
      "Annotations file (docs/annotations.md) instead of annotations.json beside the manifest.",
      "FILE");
  const QCommandLineOption noAnnotations("no-annotations",
                                         "Ignore annotations.json beside the manifest.");
  const QCommandLineOption size("size", "Window size, e.g. 1280x800.", "WxH");
  const QCommandLineOption select("select", "Select a transition.", "ORIGIN>TARGET");
  const QCommandLineOption take("take", "Select a take (manifest file value).", "NAME");
  const QCommandLineOption frame(
      "frame",
      "Show frame N of the selected take, counted on the studio's timeline: the analysed motion "
      "at 60 fps (render skeleton --frame counts at the file's own rate).",
      "N");
  const QCommandLineOption bars("bars", "Step bars panel: before, after or both.", "MODE");
  const QCommandLineOption follow("follow", "Camera follows the root: on or off.", "on|off");
  const QCommandLineOption mirrors(
      "mirrors",
      "Mirrored copies in both charts: merge (folded into their captures, the default), show "
      "or hide.",
      "merge|show|hide");
  const QCommandLineOption synth("synthesize", "Run a synthesis, e.g. walk>run:1.2:3.8:endpoint.",
                                 "ORIGIN>TARGET[:V_FROM:V_TO[:PROFILE]]");
  const QCommandLineOption beside("beside-nearest",
                                  "Show the nearest real take beside the synthesis.");
  const QCommandLineOption raise("show",
                                 "Bring a panel to the front: session, bars, band, "
                                 "synthesis, gait.",
                                 "PANEL");
  const QCommandLineOption noSettings("no-settings",
                                      "Neither read nor write saved layout and settings.");
  const QCommandLineOption timeout("timeout", "Give up a --screenshot after S seconds.", "S");
  const QCommandLineOption outside("allow-outside-manifest",
                                   "Read manifest rows that name files outside the manifest's "
                                   "folder (refused by default, docs/reliability.md).");
  parser.addOptions({help, version, config, annotations, noAnnotations, screenshot, size, select,
                     take, frame, bars, follow, mirrors, synth, beside, raise, noSettings, timeout,
                     outside});

  auto fail = [&](const QString& message) {
    parsed.exit = true;
    parsed.exitCode = 2;
    parsed.message = message + QStringLiteral("\nTry 'stepgraph-studio --help'.");
    return parsed;
  };
  if (!parser.parse(arguments)) return fail(parser.errorText());
  if (parser.isSet(help)) {
    // QCommandLineParser::helpText() needs a QCoreApplication, which must not exist yet (the
    // display check comes first): format the same text here.
    QString text =
        QStringLiteral("Usage: stepgraph-studio [options] [MANIFEST|FOLDER|FILES...]\n") +
        parser.applicationDescription() + QStringLiteral("\n\nOptions:\n");
    for (const QCommandLineOption& option :
         {help, version, config, annotations, noAnnotations, screenshot, size, select, take, frame,
          bars, follow, mirrors, synth, beside, raise, noSettings, timeout, outside}) {
      QStringList names;
      for (const QString& name : option.names())
        names << (name.size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) + name;
      QString left = QStringLiteral("  ") + names.join(QStringLiteral(", "));
      if (!option.valueName().isEmpty()) left += QStringLiteral(" ") + option.valueName();
      text += left.leftJustified(44) + QStringLiteral(" ") + option.description() +
              QStringLiteral("\n");
    }
    text += QStringLiteral(
        "\nArguments:\n  MANIFEST|FOLDER|FILES  a MANIFEST.tsv, a folder of .bvh/.amc files, or "
        "motion files\n\nWithout an X display the studio exits with code 2; run headless under\n"
        "  xvfb-run -a -s \"-screen 0 1280x1024x24\" stepgraph-studio ...\n");
    parsed.exit = true;
    parsed.message = text;
    return parsed;
  }
  if (parser.isSet(version)) {
    parsed.exit = true;
    parsed.message = QStringLiteral("stepgraph-studio " STEPGRAPH_VERSION);
    return parsed;
  }

  StudioArgs& args = parsed.args;
  args.inputs = parser.positionalArguments();
  args.configPath = parser.value(config);
  args.annotationsPath = parser.value(annotations);
  args.noAnnotations = parser.isSet(noAnnotations);
  args.allowOutsideManifest = parser.isSet(outside);
  if (!args.annotationsPath.isEmpty() && args.noAnnotations)
    return fail(QStringLiteral("--annotations and --no-annotations exclude each other"));
  args.screenshotPath = parser.value(screenshot);
  if (parser.isSet(screenshot) &&
      !args.screenshotPath.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive))
    return fail(QStringLiteral("--screenshot '%1': the studio writes PNG only (supported: .png)")
                    .arg(args.screenshotPath));
  if (parser.isSet(size)) {
    const QStringList wh = parser.value(size).split(QLatin1Char('x'));
    bool okW = false, okH = false;
    const int w = wh.size() == 2 ? wh[0].toInt(&okW) : 0;
    const int h = wh.size() == 2 ? wh[1].toInt(&okH) : 0;
    if (!okW || !okH || w < 320 || h < 240 || w > 8192 || h > 8192)
      return fail(QStringLiteral("--size expects WxH between 320x240 and 8192x8192, got '%1'")
                      .arg(parser.value(size)));
    args.windowSize = QSize(w, h);
  }
  args.select = parser.value(select);
  if (!args.select.isEmpty()) {
    QString o, t;
    if (!parseTransition(args.select, o, t))
      return fail(QStringLiteral("--select expects ORIGIN>TARGET, got '%1'").arg(args.select));
  }
  // Read back from its spelling once, here; the studio passes the TakeRef from now on.
  if (parser.isSet(take)) args.take = TakeRef::fromName(parser.value(take).toStdString());
  if (parser.isSet(frame)) {
    bool ok = false;
    const int n = parser.value(frame).toInt(&ok);
    if (!ok || n < 0)
      return fail(
          QStringLiteral("--frame expects a frame number >= 0, got '%1'").arg(parser.value(frame)));
    args.frame = n;
  }
  args.barsMode = parser.value(bars);
  if (!args.barsMode.isEmpty() && args.barsMode != "before" && args.barsMode != "after" &&
      args.barsMode != "both")
    return fail(
        QStringLiteral("--bars expects before, after or both, got '%1'").arg(args.barsMode));
  if (parser.isSet(mirrors)) {
    args.mirrors = views::mirrorModeFromName(parser.value(mirrors).toStdString());
    if (!args.mirrors)
      return fail(QStringLiteral("--mirrors expects merge, show or hide, got '%1'")
                      .arg(parser.value(mirrors)));
  }
  args.follow = parser.value(follow);
  if (!args.follow.isEmpty() && args.follow != "on" && args.follow != "off")
    return fail(QStringLiteral("--follow expects on or off, got '%1'").arg(args.follow));
  if (parser.isSet(synth)) {
    QString error;
    args.synth = parseSynth(parser.value(synth), error);
    if (!args.synth) return fail(error);
  }
  args.besideNearest = parser.isSet(beside);
  args.raiseDock = parser.value(raise);
  if (!args.raiseDock.isEmpty() &&
      !QStringList{"session", "bars", "band", "synthesis", "gait"}.contains(args.raiseDock))
    return fail(QStringLiteral("--show expects session, bars, band, synthesis or gait, got '%1'")
                    .arg(args.raiseDock));
  // Screenshots must not depend on (or disturb) the user's saved layout.
  args.noSettings = parser.isSet(noSettings) || !args.screenshotPath.isEmpty();
  if (parser.isSet(timeout)) {
    bool ok = false;
    args.timeoutS = parser.value(timeout).toInt(&ok);
    if (!ok || args.timeoutS <= 0)
      return fail(
          QStringLiteral("--timeout expects seconds > 0, got '%1'").arg(parser.value(timeout)));
  }
  if (!args.screenshotPath.isEmpty() && args.inputs.isEmpty())
    return fail(QStringLiteral("--screenshot needs a session to load (MANIFEST, FOLDER or FILES)"));
  return parsed;
}

}  // namespace stepgraph::studio
