#pragma once
// The memory a run may use as a whole (limits().memoryBytes, `--limit memory_bytes=N`), checked
// where the work grows with the input: at each take of a dataset, before a take is analysed and
// while a JSON document is built. A run that would pass it stops with a LimitError saying so,
// before the allocation, instead of ending in std::bad_alloc (10,000 tiny takes once reached
// 6 GB and the last-resort handler).
//
// The bound in force is the lowest of memory_bytes, 80 % of the machine's physical memory
// (resident bytes) and 90 % of ulimit -v (the address space, where one is set: glibc reserves
// address space well beyond what it touches). Both are read from /proc/self/statm.

#include <cstddef>
#include <cstdint>
#include <string>

namespace stepgraph::io {

struct MemoryUse {
  std::uint64_t residentBytes = 0;
  std::uint64_t virtualBytes = 0;
};
/// This process's memory now (zeros where /proc cannot tell).
MemoryUse memoryUse();

/// Throws LimitError("memory_bytes", ...) when `upcomingBytes` more would pass the bound in
/// force, naming `what` ("analysing take cmu/01_01.bvh") and what is in use.
void checkMemory(std::uint64_t upcomingBytes, const std::string& what);

/// The process's one allocation strategy, set once at start (the CLI's main): memory freed
/// stays with the process for the next take instead of going back to the kernel. With glibc's
/// defaults every motion and position buffer over 128 KiB was mapped and unmapped again, and
/// the next take paid a page fault per 4 KiB (half of `analyze`'s time was the kernel's).
/// Blocks up to 32 MiB (glibc's ceiling) come from the heap, and the heap is not trimmed; the
/// peak stays what the largest takes in flight need. GLIBC_TUNABLES set by the user win.
void keepFreedMemory();

/// Gives the heap `bytes` of memory in one system call (MADV_POPULATE_WRITE) that stays with
/// the process (keepFreedMemory) for what it allocates next. Each page a process first touches
/// otherwise costs a fault (7 us on the project's virtual machines): a short command that
/// knows its working set (`synth`: about 6 MiB, 1,500 faults, a quarter of its time) takes it
/// at once. Does nothing when GLIBC_TUNABLES is set (the heap may then be trimmed) or when the
/// kernel does not populate (before Linux 5.14).
void populateHeap(std::size_t bytes);

}  // namespace stepgraph::io
