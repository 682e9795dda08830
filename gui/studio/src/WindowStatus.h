#pragma once
// How the window's parts report to the user: a line in the status bar, and for a failure a
// message box as well. Shared by the main window and its action groups (exports, annotations).

#include <QLabel>
#include <QMessageBox>
#include <QString>
#include <QWidget>

namespace stepgraph::studio {

class WindowStatus {
 public:
  WindowStatus(QWidget* window, QLabel* line) : window_(window), line_(line) {}
  void show(const QString& text) const { line_->setText(text); }
  /// "what: message" in the status bar, and a warning box titled `what`.
  void error(const QString& what, const QString& message) const {
    line_->setText(what + QStringLiteral(": ") + message);
    QMessageBox::warning(window_, what, message);
  }
  QWidget* window() const { return window_; }

 private:
  QWidget* window_;
  QLabel* line_;
};

}  // namespace stepgraph::studio
