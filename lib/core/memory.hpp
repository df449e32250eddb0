#pragma once
// How freed memory goes back to the allocator, for loops that allocate the same arrays again
// and again (the crack-growth steps, fracture/crack_growth.hpp).
//
// glibc's malloc (mallopt(3)) serves a block above M_MMAP_THRESHOLD (128 KiB at first) by its own
// mmap and unmaps it when it is freed; then it raises the threshold to that block's size, and it
// trims the heap's free top above M_TRIM_THRESHOLD (twice the threshold). A configuration's
// assembly touches tens of MB of such blocks (the column blocks and arrays of the sparse matrix
// and of the Gram matrix, the kept cells' lists: 15–18·10³ pages in step 0 on the growth plate at
// 10⁴ DOFs) and frees them at the end of the step. In step 1 the same sizes, now below the raised
// threshold, came from a heap grown for them: fresh pages from the kernel, a fault for each one
// touched, 4–7·10³ faults and ~0.05 s of thread time in the sparse build (docs/results-growth.md,
// "Cost per step"); later steps paid as much again whenever the heap had been trimmed.
namespace pum {

/// Keeps freed memory in the process for the rest of its life: blocks up to 32 MiB (glibc's
/// largest accepted M_MMAP_THRESHOLD on 64-bit) from the heap instead of their own mapping, and
/// the heap never trimmed, so that a loop's next pass reuses pages already faulted in. The
/// process's resident size then stays at its peak. Returns false where it has no effect (not
/// glibc, or the settings were refused, as the sanitizers' allocators do). Process-wide (every
/// thread's arena); call it before the loop allocates.
bool keep_freed_memory();

}  // namespace pum
