# stepgraph-studio (Qt). Filled by the studio issue.
