// The console runs for a whole shift, and every decision's frame (colour, depth and the
// detector's maps, a few MB each) is allocated and freed. glibc raises its mmap threshold to the
// largest block freed so far (up to 32 MB), after which such buffers are carved from the heap;
// the heap then fragments and resident memory creeps up run after run (the soak measured +6%
// from run 50 to run 500). Fixing the threshold at 1 MiB keeps every frame-sized block in a
// mapping of its own, given back to the system when it is freed.
#pragma once

namespace busboy {

// Call once at the start of main, before other threads start. Where the C library is not glibc,
// does nothing.
void keepLargeBuffersMapped();

}  // namespace busboy
