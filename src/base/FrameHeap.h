#pragma once

namespace rglvtk {

// Keeps the heap memory Mesa's llvmpipe frees during a frame for its next
// allocation instead of handing it back to the system (called when the
// first device opens; idempotent).
//
// llvmpipe bins each draw's primitives into blocks it mallocs and frees
// again once they are rasterised: a fenced piece of 32768 points
// (vtk/DirectMapper) is some megabytes of them. With glibc's default trim
// threshold (128 kB, until the process frees its first large mmap()ed
// block, which raises it up to 64 MB) every free at the top of the heap
// shrinks it with brk() and the next piece faults the same pages in again,
// zero-filled: about a quarter of the CPU of a frame of 1e6 points in a
// fresh R process. Setting the threshold to the 64 MB glibc itself reaches
// in a session that has freed a large vector makes a fresh process behave
// as such a session does. Memory freed below it stays with the process
// until releaseFreeMemory() (base/Memory.h) trims it: when a device
// closes or its frame shrinks. (Once a threshold is set glibc stops moving
// its mmap() threshold, which a fresh process has at 128 kB: it is set to
// the 32 MB glibc's adjustment ends at, so that R's vectors below that are
// not mmap()ed and page-faulted on every allocation.)
void keepFrameHeap();

}  // namespace rglvtk
