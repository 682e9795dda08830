#include <cstdio>
int main() { std::puts("stepgraph"); return 0; }
