// What the process holds right now, read from Linux's /proc/self: resident memory, its peak and
// open file descriptors. Used by `xstiff bench --load` to show that a long sweep stays flat
// (docs/batch.md, "Load and thread safety"). Values are -1 where /proc is not readable.
#pragma once

namespace xstiff {

struct ProcessResources {
  long rss_kib = -1;   // VmRSS: resident set now, KiB
  long hwm_kib = -1;   // VmHWM: peak resident set since the process started, KiB
  // malloc'ed and not yet freed, all arenas (glibc mallinfo2), KiB. Flat while RSS grows means
  // the allocator keeps freed pages (or memory comes from mmap outside malloc), not a leak of
  // malloc'ed blocks.
  long heap_kib = -1;
  int mappings = -1;   // lines of /proc/self/maps: a leak of mmap'ed regions shows here
  int open_fds = -1;   // entries of /proc/self/fd (the directory stream's own fd not counted)
};

ProcessResources ReadProcessResources();

// Hands the pages malloc holds free (in every thread's arena) back to the system (glibc
// malloc_trim). Afterwards RSS is what the process really holds: the way to tell a leak from
// an allocator keeping freed memory for reuse.
void ReleaseFreeHeap();

}  // namespace xstiff
