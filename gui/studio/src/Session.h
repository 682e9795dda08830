#pragma once
// The studio's session is the pipeline's (pipeline/Session.h: loaded takes, their analysis,
// prepared motions and clips kept in memory); what the studio derives from it to show it is
// here: the title and the browser's tree.

#include <QString>

#include "SessionTree.h"
#include "stepgraph/pipeline/Session.h"

namespace stepgraph::studio {

using Session = pipeline::Session;

/// "MANIFEST.tsv: 16 takes, 9 transitions", for titles.
QString sessionTitle(const Session& session);

/// The browser's tree (participants, transitions, takes with status, failures).
SessionTree sessionTree(const Session& session);

}  // namespace stepgraph::studio
