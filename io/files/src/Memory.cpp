// The run's memory against its bound (Memory.h).
#include "stepgraph/io/Memory.h"

#include <fcntl.h>
#include <malloc.h>
#include <sys/mman.h>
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

void populateHeap(std::size_t bytes) {
#ifdef MADV_POPULATE_WRITE
  if (std::getenv("GLIBC_TUNABLES")) return;
  void* block = std::malloc(bytes);
  if (!block) return;
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto start = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t begin = (start + page - 1) & ~(page - 1);
  const std::uintptr_t end = (start + bytes) & ~(page - 1);
  // Failure (an older kernel, memory refused) leaves the pages to be faulted in as touched.
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
  std::free(block);
#else
  (void)bytes;
#endif
}

MemoryUse memoryUse() {
  // Called before every take and, by the ASF/AMC reader, at every frame line: a plain
  // open/read/close (stdio's FILE adds an fstat and a buffer) of a line of two numbers.
  MemoryUse use;
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return use;
  char text[128];
  const ssize_t n = ::read(fd, text, sizeof text - 1);
  ::close(fd);
  if (n <= 0) return use;
  text[n] = '\0';
  unsigned long long size = 0, resident = 0;
  if (std::sscanf(text, "%llu %llu", &size, &resident) == 2) {
    const auto page = static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
    use.virtualBytes = size * page;
    use.residentBytes = resident * page;
  }
  return use;
}

void checkMemory(std::uint64_t upcomingBytes, const std::string& what) {
  const MemoryUse use = memoryUse();
  if (use.residentBytes == 0) return;  // no /proc: nothing to measure against
  std::uint64_t bound = limits().memoryBytes;
  std::string why = "memory_bytes";
  // The machine's memory does not change during a run: asked once (sysconf(_SC_PHYS_PAGES) is a
  // sysinfo call each time).
  static const std::uint64_t physical = [] {
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    return pages > 0 && page > 0
               ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page)
               : std::uint64_t{0};
  }();
  if (physical > 0) {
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
