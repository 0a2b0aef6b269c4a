#pragma once

namespace emtrust {

// The streaming verbs receive, decode and send video and B-scan frames of megabytes, dozens a
// second. glibc serves such blocks with a fresh mmap each (and returns the heap's top to the
// system soon after), so every frame paid for its pages again: a quarter of `run`'s time went to
// page faults (perf, 720x576 video). Kept in the heap, the same pages serve the next frame.
// For a process's main(), before its threads start.
void KeepLargeBlocksInTheHeap();

// The other side of it: the heap then keeps its high-water mark, so frames that once piled up
// (a recording thread held up by the disk or by the machine's other load) would stay resident
// for the rest of the process. Returns the free pages of every arena to the system: now and then
// (a recording thread twice a second), not for every frame.
void ReturnFreeHeapPages();

}  // namespace emtrust
