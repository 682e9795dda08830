#include "SynthesisSummary.h"

#include <QObject>
#include <QRegularExpression>

#include "stepgraph/analytics/SynthesisAcceptance.h"

namespace stepgraph::studio {

namespace {
QString q(const std::string& s) {
  return QString::fromStdString(s).toHtmlEscaped();
}
QString num(double v, int decimals = 2) {
  return QString::number(v, 'f', decimals);
}
}  // namespace

QString writtenQualityHtml(const SynthesisOutcome& outcome) {
  if (!outcome.quality) {
    if (outcome.qualityError.isEmpty()) return QString();
    return QObject::tr("<p style='color:#8a5a00'>As written: not measured (%1).</p>")
        .arg(outcome.qualityError.toHtmlEscaped());
  }
  const MotionQuality& w = *outcome.quality;
  const std::optional<double> gMin = w.minFlightGravityMps2(), gMax = w.maxFlightGravityMps2();
  const QString flights = w.flights.empty() ? QObject::tr("no flight")
                          : gMin
                              ? QObject::tr("%1 flights, falling at %2-%3 m/s&sup2;")
                                    .arg(w.flights.size())
                                    .arg(num(*gMin, 1), num(*gMax, 1))
                              : QObject::tr("%1 flights (too short to fit)").arg(w.flights.size());
  QString html =
      QObject::tr(
          "<p><b>As written</b> (BVH read back, contacts re-detected): %1; heading drifts %2&deg;, "
          "pelvis within %3&deg; of its travel; roughest seam %4&times; the interior; planted "
          "knees &ge; %5&deg;; foot lock missed %6 of %7 frames; skating mean %8 cm; "
          "start %9 m/s, end %10 m/s.</p>")
          .arg(flights, num(w.headingDriftDeg, 1), num(w.maxFacingVsTravelDeg, 1),
               num(w.maxSeamAccelerationRatio), num(w.minPlantedKneeFlexionDeg(), 1))
          .arg(w.lock.missedFrames)
          .arg(w.lock.plantedFrames)
          .arg(num(w.meanSkatingCm, 1), num(w.start.meanSpeedMps), num(w.end.meanSpeedMps));
  QStringList unmet;
  for (const AcceptanceCheck& check : checkAcceptance(w, outcome.expectations))
    if (!check.met) unmet << q(check.key + ": " + check.measured + " (must: " + check.limit + ")");
  html += unmet.isEmpty()
              ? QObject::tr("<p>Meets every acceptance threshold.</p>")
              : QStringLiteral("<p style='color:#8a5a00'>%1<br>%2</p>")
                    .arg(QObject::tr("Not accepted:"), unmet.join(QStringLiteral("<br>")));
  return html;
}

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
  if (r.window.nearestTake)
    html += QObject::tr("; step count from the nearest take <i>%1</i> (target side %2 m/s)")
                .arg(q(r.window.nearestTake->name()), num(r.window.nearestTargetMps));
  html += QStringLiteral("</p><p>%1</p>").arg(QObject::tr("Velocities in m/s."));

  // The panel is narrow (the text gets about 270 px of it): per step one short row that never
  // wraps (the step is named by its aligned index, as on the band's axis), and its clips on a
  // line of their own below it, by file name (the folder is in the report), wrapping between
  // words.
  // Padding on the sides only: the table has to fit the panel's width with a pixel to spare.
  const QString cell =
      QStringLiteral("<td style='white-space:nowrap; padding-left:2px; padding-right:2px'>%1</td>");
  const QString head =
      QStringLiteral("<th style='white-space:nowrap; padding-left:2px; padding-right:2px'>%1</th>");
  html += QStringLiteral("<table width='100%' cellspacing='0' cellpadding='0' border='1'><tr>");
  for (const QString& h : {QObject::tr("step"), QObject::tr("action"), QObject::tr("foot"),
                           QObject::tr("wanted"), QObject::tr("achieved")})
    html += head.arg(h);
  html += QStringLiteral("</tr>");
  for (const SynthesizedStep& s : r.steps) {
    html += QStringLiteral("<tr>");
    for (const QString& v :
         {QString::number(s.plan.alignedStep), q(s.plan.action),
          QString::fromLatin1(footName(s.plan.foot)), num(s.plan.wantedMps), num(s.achievedMps)})
      html += cell.arg(v);
    html += QStringLiteral("</tr>");
    QStringList clips;
    for (const SynthesizedClip& c : s.clips) {
      const size_t slash = c.take.id.find_last_of('/');
      const std::string name = slash == std::string::npos ? c.take.id : c.take.id.substr(slash + 1);
      // May wrap between a clip's name and its weight: an ACCAD or Bandai name alone takes
      // most of the panel's width.
      clips << QStringLiteral("%1%2 %3").arg(
          q(name), c.take.mirrored ? QObject::tr(" mirrored") : QString(), num(c.weight));
    }
    if (!clips.isEmpty())
      html += QStringLiteral("<tr><td colspan='5' style='padding-left:12px'>%1 %2</td></tr>")
                  .arg(QObject::tr("clips:"), clips.join(QStringLiteral(", ")));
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
  html += writtenQualityHtml(outcome);
  // Warnings name takes by path; the panel is narrow, so by file name (the report keeps the
  // paths): "cmu_asfamc/127/127_04.amc#mirror" -> "127_04.amc#mirror".
  static const QRegularExpression folders(QStringLiteral("[^\\s,()/]+/(?=[^\\s,()]*[^\\s,()/])"));
  const auto shortPaths = [](const std::string& w) {
    QString text = QString::fromStdString(w);
    text.remove(folders);
    return text.toHtmlEscaped();
  };
  QStringList warnings;
  for (const std::string& w : r.warnings) warnings << shortPaths(w);
  for (const std::string& w : r.profile.warnings) warnings << shortPaths(w);
  if (!warnings.isEmpty())
    html += QStringLiteral("<p style='color:#8a5a00'>") + warnings.join(QStringLiteral("<br>")) +
            QStringLiteral("</p>");
  return html;
}

}  // namespace stepgraph::studio
