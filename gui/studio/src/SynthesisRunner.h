#pragma once
// Runs synthesize() (the analytics core's, as `stepgraph synth` does) off the UI thread. Requests
// arriving while one runs are coalesced: only the newest waits, so dragging a velocity slider
// previews continuously without queueing up stale work.

#include <QFutureWatcher>
#include <QObject>
#include <memory>
#include <optional>
#include <string>

#include "Session.h"
#include "stepgraph/analytics/MotionQuality.h"
#include "stepgraph/analytics/Synthesis.h"
#include "stepgraph/views/SynthesisOverlay.h"

namespace stepgraph::studio {

struct SynthesisOutcome {
  std::shared_ptr<const Session> session;  ///< the session it was synthesised from
  SynthesisRequest request;
  std::optional<SynthesisResult> result;
  std::string reportJson;  ///< the stepgraph.synthesis/1 report of the result
  std::optional<views::SynthesisOverlay> overlay;  ///< parsed back from reportJson
  /// The motion's quality as written (its BVH text read back, contacts re-detected by the
  /// table's detector: pipeline/WrittenQuality.h), as `stepgraph synth --report` gives it, and
  /// what it was measured against; absent when it could not be measured (qualityError says why).
  std::optional<MotionQuality> quality;
  QualityExpectations expectations;
  QString qualityError;
  QString error;
  bool final = true;  ///< false for a live preview while a slider moves
  double elapsedMs = 0.0;
};

class SynthesisRunner : public QObject {
  Q_OBJECT
 public:
  explicit SynthesisRunner(QObject* parent = nullptr);
  ~SynthesisRunner() override;

  void request(std::shared_ptr<const Session> session, const SynthesisRequest& request, bool final);
  bool busy() const { return running_; }
  /// Processes events until idle (tests, --screenshot).
  bool waitForIdle(int timeoutMs);

 signals:
  void started();
  void finished(std::shared_ptr<const SynthesisOutcome> outcome);

 private:
  struct Pending {
    std::shared_ptr<const Session> session;
    SynthesisRequest request;
    bool final = true;
  };
  void launch(Pending pending);

  bool running_ = false;
  std::optional<Pending> pending_;
};

/// The synthesis itself, callable without a runner (tests).
std::shared_ptr<SynthesisOutcome> runSynthesis(std::shared_ptr<const Session> session,
                                               const SynthesisRequest& request);

}  // namespace stepgraph::studio
