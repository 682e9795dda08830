#pragma once
// The command line of stepgraph-studio. Parsed before QApplication exists, because the display
// check (and --help) must work without a display.

#include <QSize>
#include <QString>
#include <QStringList>
#include <optional>

#include "stepgraph/analytics/TakeRef.h"
#include "stepgraph/views/TransitionChartView.h"

namespace stepgraph::studio {

/// A synthesis request from the command line: "walk>run:1.2:3.8[:profile]".
struct SynthRequest {
  QString origin, target;
  /// Default: the graph's first (last) mean step velocity, clamped into the origin's (target's)
  /// bounds (SynthesisPanel::defaultVelocityMps).
  std::optional<double> vFromMps, vToMps;
  QString profile;  ///< empty: the panel's default
};

struct StudioArgs {
  QStringList inputs;           ///< manifest, folder or motion files
  QString configPath;           ///< analysis config (JSON) applied before loading
  QString annotationsPath;      ///< annotations file instead of the one beside the manifest
  bool noAnnotations = false;   ///< no annotations, not even the file beside the manifest
  QString screenshotPath;       ///< non-empty: render, grab the window, write it, exit
  QSize windowSize;             ///< invalid: the saved or default size
  QString select;               ///< "origin>target"
  std::optional<TakeRef> take;  ///< --take NAME (manifest value, "#mirror" for a mirrored copy)
  std::optional<int> frame;     ///< 3D view frame
  QString barsMode;             ///< before | after | both
  QString follow;               ///< on | off
  std::optional<views::MirrorMode> mirrors;  ///< --mirrors merge|show|hide (none: as they are)
  std::optional<SynthRequest> synth;
  bool besideNearest = false;  ///< show the nearest real take beside the synthesis
  QString raiseDock;           ///< dock to bring to the front: session|bars|band|synthesis
  bool noSettings = false;     ///< neither read nor write QSettings (screenshots, tests)
  /// Read manifest rows outside the manifest's folder (io::FilePolicy), as the CLI's flag.
  bool allowOutsideManifest = false;
  int timeoutS = 300;  ///< --screenshot gives up after this long
};

/// Result of parsing: either args, or a message (help, version or error) and an exit code.
struct ParsedArgs {
  StudioArgs args;
  bool exit = false;
  int exitCode = 0;
  QString message;  ///< printed to stdout when exitCode == 0, to stderr otherwise
};

ParsedArgs parseStudioArgs(const QStringList& arguments);

/// "walk>run" -> ("walk", "run"); false when malformed.
bool parseTransition(const QString& text, QString& origin, QString& target);

}  // namespace stepgraph::studio
