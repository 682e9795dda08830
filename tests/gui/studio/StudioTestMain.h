// The main() of every studio test program: skip (77, CTest's SKIP_RETURN_CODE) without a
// display or without the shared data, except that missing data fails where it is required
// (test::dataRequired(), as CI sets it); then run the QTest object with its own settings folder.
#pragma once

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <iostream>
#include <string>

#include "TestData.h"
#include "stepgraph/views/Display.h"

namespace stepgraph::test {

/// `missingData` is empty when the data the tests read is there, else the message of
/// test::missingDataMessage() or missingC3dMessage().
template <typename TestObject>
int runStudioTests(int argc, char** argv, const char* program, const std::string& missingData) {
  std::string why;
  if (!views::displayAvailable(&why)) {
    std::cerr << program << ": skipped: " << why << "\n";
    return 77;
  }
  if (!missingData.empty()) {
    // The message says whether this is a failure (TestData.h: missingDataMessage).
    std::cerr << program << ": " << missingData << "\n";
    return dataRequired() ? 1 : 77;
  }
  // Saved settings go to a private folder (settingsPersistLayoutAndRecentSessions).
  QTemporaryDir config;
  qputenv("XDG_CONFIG_HOME", config.path().toLocal8Bit());
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("stepgraph");
  QApplication::setApplicationName("stepgraph-studio-tests");
  TestObject test;
  return QTest::qExec(&test, argc, argv);
}

}  // namespace stepgraph::test
