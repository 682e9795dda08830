#pragma once
// What the session browser shows, computed from a session without Qt widgets (so the rules
// are testable): participant > transition > take, each take with its status, plus the derived
// transitions and the files that failed to load.

#include <string>
#include <vector>

#include "stepgraph/analytics/TakeRef.h"

namespace stepgraph::studio {

enum class TakeStatus { Loaded, Warnings, Disagreements, Dropped, Failed };
const char* takeStatusName(TakeStatus status);

struct TakeRow {
  TakeRef take;
  std::string label;  ///< shown text
  TakeStatus status = TakeStatus::Loaded;
  std::string summary;               ///< one line for the status column
  std::vector<std::string> details;  ///< warnings, disagreements, why dropped (tooltip)
  int stepCount = 0;
};

struct TransitionRow {
  std::string origin, target;
  bool derived = false;
  std::string note;     ///< "2+1+0, key max", "from run>walk"
  std::string tooltip;  ///< what the note means
  std::vector<TakeRow> takes;
};

struct ParticipantRow {
  std::string name;
  std::vector<TransitionRow> transitions;
  std::vector<TakeRow> otherTakes;  ///< takes in no transition (steady locomotion)
};

struct FailureRow {
  std::string file;
  /// The status column: the error itself, "line 4: ... (expected ...)" (the file is in the
  /// first column already, and a long path would push the error out of sight).
  std::string summary;
  std::string message;  ///< the full "file:line: message" (tooltip)
};

struct SessionTree {
  std::vector<ParticipantRow> participants;
  std::vector<TransitionRow> derived;  ///< graphs without takes of their own
  std::vector<FailureRow> failures;
  int takeCount = 0;
};

}  // namespace stepgraph::studio
