#pragma once
// Persistent settings (QSettings), or none at all: screenshots and tests must neither depend on
// nor disturb the user's saved layout, so every read falls back to the default when disabled.

#include <QSettings>
#include <QStringList>
#include <QVariant>
#include <memory>

namespace stepgraph::studio {

class StudioSettings {
 public:
  explicit StudioSettings(bool enabled);

  bool enabled() const { return settings_ != nullptr; }
  QVariant value(const QString& key, const QVariant& fallback = {}) const;
  void setValue(const QString& key, const QVariant& value);

  /// Recent sessions, newest first; each is the list of inputs it was opened from.
  QList<QStringList> recentSessions() const;
  void addRecentSession(const QStringList& inputs);
  void clearRecentSessions();

  static constexpr int kMaxRecent = 10;

 private:
  std::unique_ptr<QSettings> settings_;
};

}  // namespace stepgraph::studio
