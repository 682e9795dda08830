namespace stepgraph {}
