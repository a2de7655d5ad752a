// xstiff bench --load N: N short runs through RunBatch in chunks, with the process's memory,
// file descriptors and GL contexts after every chunk, and a computed verdict on whether they
// stay flat (docs/batch.md, "Load and thread safety").
#pragma once

namespace xstiff::cli {

struct LoadBenchOptions {
  int runs = 1000;      // total short runs
  int chunks = 10;      // RunBatch calls, runs / chunks each (the last takes the remainder)
  int jobs = 0;         // worker threads per RunBatch; 0 = all cores
  bool render = false;  // --render: every run also writes small video frames (160x120)
};

// Prints the per-chunk table and the verdict to stdout; 0 if every run passed and nothing
// leaked, 1 otherwise.
int RunLoadBench(const LoadBenchOptions& options);

}  // namespace xstiff::cli
