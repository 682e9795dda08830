// stepgraph-studio: the Qt application. Checks for a display before Qt or VTK touch X (Debian's
// VTK segfaults without one), then shows the main window or, with --screenshot, renders it once
// to a PNG and exits.
#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QSurfaceFormat>
#include <iostream>
#include <string>

#include "MainWindow.h"
#include "Screenshot.h"
#include "StudioArgs.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/views/Display.h"

int main(int argc, char** argv) {
  QStringList arguments;
  for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
  const stepgraph::studio::ParsedArgs parsed = stepgraph::studio::parseStudioArgs(arguments);
  if (parsed.exit) {
    (parsed.exitCode == 0 ? std::cout : std::cerr) << parsed.message.toStdString() << "\n";
    return parsed.exitCode;
  }

  std::string why;
  if (!stepgraph::views::displayAvailable(&why)) {
    std::cerr << "stepgraph-studio: " << why << "\n";
    return 2;
  }

  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("stepgraph"));
  QApplication::setApplicationName(QStringLiteral("stepgraph-studio"));
  QApplication::setApplicationVersion(QStringLiteral(STEPGRAPH_VERSION));

  const stepgraph::studio::StudioArgs& args = parsed.args;
  if (args.allowOutsideManifest) {
    stepgraph::io::FilePolicy policy = stepgraph::io::filePolicy();
    policy.readOutsideManifestFolder = true;
    stepgraph::io::setFilePolicy(policy);
  }
  stepgraph::studio::MainWindow window(!args.noSettings);
  if (!args.screenshotPath.isEmpty()) return stepgraph::studio::runScreenshot(window, args);

  window.show();
  window.applyStartupArgs(args);
  return app.exec();
}
