#ifndef RIDGELINE_SERVER_MALLOC_POLICY_H_
#define RIDGELINE_SERVER_MALLOC_POLICY_H_

namespace ridgeline {

// Sets glibc's allocator up for a process that runs detections one after
// another: one arena for every thread, no memory mapped per allocation, and
// freed memory kept for the next request.
//
// Why: a detection allocates and frees a few hundred bytes per triangle in
// blocks of tens to hundreds of megabytes. By default glibc maps each block
// above 32 MiB (and, on a worker thread, whole per-thread heaps) afresh and
// unmaps it when freed, so every request pays a page fault per 4 KiB it
// touches; on this kind of VM that was 2.5-3x the in-process time of a
// 1M-triangle request (ridgeline-bench, rpc / in-proc) and made 4M triangles
// cost 6x 1M instead of 4x. Kept memory is reused without faults. The cost:
// the process would hold on to its largest request's peak, so the service
// calls ReleaseFreeMemory once it has been idle for a moment: back-to-back
// requests keep the win, an idle server gives the memory back. Workers are few
// (one per core), so one arena's lock is negligible next to detection.
//
// Call first thing in main(), before any thread starts. Linux/glibc only; a
// no-op elsewhere.
void TuneMallocForDetection();

// Returns the heap's free pages to the system (glibc's malloc_trim): the
// RSS falls back to what is in use. Cost: proportional to the heap; call
// when no request is running. A no-op off glibc.
void ReleaseFreeMemory();

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_MALLOC_POLICY_H_
