// PNG encoding off the render thread: a small bounded queue drained by worker threads.
//
// The render thread reads a frame back and hands it over; zlib runs in parallel with the
// next frame's rendering. The bound keeps memory at `capacity` frames (2.7 MB each at
// 1280x720) and makes a slow disk slow the renderer down instead of filling memory.
// Image buffers are recycled so a long run does not allocate a frame per frame.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/image.h"
#include "render/png_io.h"

namespace xstiff {

class PngWriteQueue {
 public:
  explicit PngWriteQueue(const PngOptions& options, int workers = 1, size_t capacity = 4);
  // Joins the workers; errors not collected by Finish() are dropped, so call Finish().
  ~PngWriteQueue();
  PngWriteQueue(const PngWriteQueue&) = delete;
  PngWriteQueue& operator=(const PngWriteQueue&) = delete;

  // An image buffer to render into: a recycled one when available, else empty.
  Image TakeBuffer();

  // Queues `image` to be written to `path`, blocking while the queue is full. Rethrows the
  // first error a worker met (unwritable folder, full disk) so a run stops early.
  void Push(std::string path, Image image);
  // The same, with `finish` run on the image by the worker before it is encoded (the row flip
  // and the frame's 2D layer, FinishFrame), so that work too is off the render thread.
  void Push(std::string path, Image image, std::function<void(Image&)> finish);

  // Waits until every queued image is on disk; rethrows the first worker error.
  void Finish();

  size_t Written() const;

 private:
  void Work();
  void RethrowLocked();

  const PngOptions options_;
  const size_t capacity_;
  const size_t worker_count_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  struct Job {
    std::string path;
    Image image;
    std::function<void(Image&)> finish;  // may be empty
  };
  std::deque<Job> jobs_;
  std::vector<Image> spare_;  // recycled buffers
  size_t busy_ = 0;           // jobs taken by workers, not yet written
  size_t written_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

}  // namespace xstiff
