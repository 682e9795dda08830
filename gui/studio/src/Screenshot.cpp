#include "Screenshot.h"

#include <QApplication>
#include <QBuffer>
#include <QElapsedTimer>
#include <QImage>
#include <iostream>

#include "MainWindow.h"
#include "stepgraph/io/AtomicFile.h"

namespace stepgraph::studio {

int runScreenshot(MainWindow& window, const StudioArgs& args) {
  // A fixed size unless asked otherwise, so screenshots are reproducible.
  window.resize(args.windowSize.isValid() ? args.windowSize : QSize(1440, 900));
  window.show();
  QApplication::processEvents();
  QString error;
  if (!window.applyArgsAndWait(args, error)) {
    std::cerr << "stepgraph-studio: --screenshot: " << error.toStdString() << "\n";
    return 1;
  }
  // Let layouts settle and the GL widgets paint once at their final size.
  QElapsedTimer settle;
  settle.start();
  while (settle.elapsed() < 300) QApplication::processEvents(QEventLoop::AllEvents, 20);
  const QImage image = window.grabWindow();
  if (image.isNull()) {
    std::cerr << "stepgraph-studio: --screenshot: grabbing the window failed\n";
    return 1;
  }
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (!image.convertToFormat(QImage::Format_RGB888).save(&buffer, "PNG")) {
    std::cerr << "stepgraph-studio: --screenshot: encoding the PNG failed\n";
    return 1;
  }
  try {
    io::writeFileAtomic(args.screenshotPath.toStdString(),
                        std::string_view(png.constData(), png.size()));
  } catch (const std::exception& e) {
    std::cerr << "stepgraph-studio: --screenshot: " << e.what() << "\n";
    return 1;
  }
  std::cout << "wrote " << args.screenshotPath.toStdString() << " (" << image.width() << "x"
            << image.height() << ")\n";
  return 0;
}

}  // namespace stepgraph::studio
