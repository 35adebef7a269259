#ifndef RIDGELINE_SERVER_MALLOC_POLICY_H_
#define RIDGELINE_SERVER_MALLOC_POLICY_H_

namespace ridgeline {

// Makes every thread allocate from glibc's one main arena.
//
// Why: a detection allocates and frees a few hundred bytes per triangle in
// blocks of tens of megabytes. On a worker thread, glibc serves those from a
// per-thread arena whose heaps it maps and unmaps per request, so every
// request pays a page fault per 4 KiB touched again -- measured at 2.5-3x
// the in-process time of a 1M-triangle request on a 2-core VM
// (ridgeline-bench, rpc / in-proc). The main arena keeps its pages between
// requests. Workers are few (one per core), so arena lock contention is
// negligible next to detection.
//
// Call first thing in main(), before any thread starts. Linux/glibc only; a
// no-op elsewhere.
void UseOneMallocArena();

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_MALLOC_POLICY_H_
