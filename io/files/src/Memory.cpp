// The run's memory against its bound (Memory.h).
#include "stepgraph/io/Memory.h"

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "stepgraph/analytics/Limits.h"

namespace stepgraph::io {

namespace {

std::string mib(std::uint64_t bytes) {
  char buf[32];
  const double m = static_cast<double>(bytes) / 1048576.0;
  std::snprintf(buf, sizeof buf, m < 10.0 ? "%.1f MiB" : "%.0f MiB", m);
  return buf;
}

}  // namespace

void keepFreedMemory() {
  if (std::getenv("GLIBC_TUNABLES")) return;  // the user's choice
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
}

MemoryUse memoryUse() {
  MemoryUse use;
  FILE* statm = std::fopen("/proc/self/statm", "r");
  if (!statm) return use;
  unsigned long long size = 0, resident = 0;
  if (std::fscanf(statm, "%llu %llu", &size, &resident) == 2) {
    const auto page = static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
    use.virtualBytes = size * page;
    use.residentBytes = resident * page;
  }
  std::fclose(statm);
  return use;
}

void checkMemory(std::uint64_t upcomingBytes, const std::string& what) {
  const MemoryUse use = memoryUse();
  if (use.residentBytes == 0) return;  // no /proc: nothing to measure against
  std::uint64_t bound = limits().memoryBytes;
  std::string why = "memory_bytes";
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) {
    const auto physical = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
    if (physical / 10 * 8 < bound) {
      bound = physical / 10 * 8;
      why = "80 % of the physical memory, " + mib(physical);
    }
  }
  // "analysing take X would need about 300 MiB more, with 60 MiB in use", or, with nothing
  // more asked for, "loading take X: 60 MiB in use".
  auto needs = [&](std::uint64_t inUse, const char* of) {
    return upcomingBytes > 0 ? what + " would need about " + mib(upcomingBytes) + " more, with " +
                                   mib(inUse) + of + " in use"
                             : what + ": " + mib(inUse) + of + " in use";
  };
  if (use.residentBytes + upcomingBytes > bound) {
    const bool configured = why == "memory_bytes";
    throw LimitError("memory_bytes",
                     needs(use.residentBytes, "") + ", more than the run may use" +
                         (configured ? std::string()
                                     : " (" + why +
                                           "; or set a lower --limit "
                                           "memory_bytes=N)"),
                     configured);
  }
  struct rlimit space {};
  if (::getrlimit(RLIMIT_AS, &space) == 0 && space.rlim_cur != RLIM_INFINITY) {
    const auto addressBound = static_cast<std::uint64_t>(space.rlim_cur) / 10 * 9;
    if (use.virtualBytes + upcomingBytes > addressBound) {
      throw LimitError("memory_bytes",
                       needs(use.virtualBytes, " of address space") +
                           ", more than the run may use (90 % of ulimit -v, " +
                           mib(static_cast<std::uint64_t>(space.rlim_cur)) +
                           ": raise the ulimit to go further)",
                       /*hint=*/false);
    }
  }
}

}  // namespace stepgraph::io
