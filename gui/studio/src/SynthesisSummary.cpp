#include "SynthesisSummary.h"

#include <QObject>

namespace stepgraph::studio {

namespace {
QString q(const std::string& s) {
  return QString::fromStdString(s).toHtmlEscaped();
}
QString num(double v, int decimals = 2) {
  return QString::number(v, 'f', decimals);
}
}  // namespace

QString synthesisSummaryHtml(const SynthesisOutcome& outcome) {
  if (!outcome.result) return QString();
  const SynthesisResult& r = *outcome.result;
  QString html;
  html += QStringLiteral("<p><b>%1 %2 m/s &rarr; %3 %4 m/s</b>, %5 profile, &lambda; = %6</p>")
              .arg(q(r.request.origin), num(r.request.vFromMps), q(r.request.target),
                   num(r.request.vToMps), QString::fromLatin1(profileKindName(r.request.profile)),
                   num(r.profile.lambda, 3));
  html += QObject::tr("<p>%1 steps (aligned %2 to %3), %4 frames at %5 fps, %6 s")
              .arg(r.steps.size())
              .arg(r.window.firstAligned)
              .arg(r.window.lastAligned)
              .arg(r.motion.frameCount())
              .arg(num(1.0 / r.frameTimeS, 0))
              .arg(num(r.motion.durationS()));
  if (!r.window.nearestTake.empty())
    html += QObject::tr("; step count from the nearest take <i>%1</i> (target side %2 m/s)")
                .arg(q(r.window.nearestTake), num(r.window.nearestTargetMps));
  html += QStringLiteral("</p>");

  html += QStringLiteral(
      "<table cellspacing='0' cellpadding='2' border='1' style='border-collapse:collapse'>"
      "<tr><th>step</th><th>aligned</th><th>action</th><th>foot</th><th>wanted</th>"
      "<th>achieved</th><th>clips</th></tr>");
  for (size_t i = 0; i < r.steps.size(); ++i) {
    const SynthesizedStep& s = r.steps[i];
    QStringList clips;
    for (const SynthesizedClip& c : s.clips)
      clips << QStringLiteral("%1%2 %3").arg(
          q(c.take), c.mirrored ? QStringLiteral("#m") : QString(), num(c.weight));
    html += QStringLiteral(
                "<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td><td>%5</td><td>%6</td>"
                "<td>%7</td></tr>")
                .arg(i)
                .arg(s.plan.alignedStep)
                .arg(q(s.plan.action), QString::fromLatin1(footName(s.plan.foot)),
                     num(s.plan.wantedMps), num(s.achievedMps), clips.join(QStringLiteral(", ")));
  }
  html += QStringLiteral("</table>");

  const QualityMetrics& m = r.metrics;
  html += QObject::tr(
              "<p>Velocity RMSE %1 m/s (max %2); foot skating mean %3 cm, max %4 cm "
              "(before foot locking %5 / %6 cm); seam angular jump %7 rad/s (interior %8); "
              "penetration max %9 cm.</p>")
              .arg(num(m.velocityRmseMps, 3), num(m.velocityMaxErrorMps, 3), num(m.meanSlideCm),
                   num(m.maxSlideCm), num(r.meanSlideBeforeIkCm), num(r.maxSlideBeforeIkCm),
                   num(m.seamAngularJumpRadPs, 1), num(m.interiorAngularJumpRadPs, 1),
                   num(m.penetrationMaxCm));
  QStringList warnings;
  for (const std::string& w : r.warnings) warnings << q(w);
  for (const std::string& w : r.profile.warnings) warnings << q(w);
  if (!warnings.isEmpty())
    html += QStringLiteral("<p style='color:#8a5a00'>") + warnings.join(QStringLiteral("<br>")) +
            QStringLiteral("</p>");
  return html;
}

}  // namespace stepgraph::studio
