#include "StudioSettings.h"

namespace stepgraph::studio {

StudioSettings::StudioSettings(bool enabled) {
  if (enabled)
    settings_ = std::make_unique<QSettings>(QStringLiteral("stepgraph"),
                                            QStringLiteral("stepgraph-studio"));
}

QVariant StudioSettings::value(const QString& key, const QVariant& fallback) const {
  return settings_ ? settings_->value(key, fallback) : fallback;
}

void StudioSettings::setValue(const QString& key, const QVariant& value) {
  if (settings_) settings_->setValue(key, value);
}

QList<QStringList> StudioSettings::recentSessions() const {
  QList<QStringList> sessions;
  if (!settings_) return sessions;
  const int count = settings_->beginReadArray(QStringLiteral("recentSessions"));
  for (int i = 0; i < count; ++i) {
    settings_->setArrayIndex(i);
    const QStringList inputs = settings_->value(QStringLiteral("inputs")).toStringList();
    if (!inputs.isEmpty()) sessions.append(inputs);
  }
  settings_->endArray();
  return sessions;
}

void StudioSettings::addRecentSession(const QStringList& inputs) {
  if (!settings_ || inputs.isEmpty()) return;
  QList<QStringList> sessions = recentSessions();
  sessions.removeAll(inputs);
  sessions.prepend(inputs);
  while (sessions.size() > kMaxRecent) sessions.removeLast();
  settings_->beginWriteArray(QStringLiteral("recentSessions"), sessions.size());
  for (int i = 0; i < sessions.size(); ++i) {
    settings_->setArrayIndex(i);
    settings_->setValue(QStringLiteral("inputs"), sessions[i]);
  }
  settings_->endArray();
}

void StudioSettings::clearRecentSessions() {
  if (!settings_) return;
  settings_->remove(QStringLiteral("recentSessions"));
}

}  // namespace stepgraph::studio
