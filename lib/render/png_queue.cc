#include "render/png_queue.h"

#include <stdexcept>
#include <utility>

#include "common/errors.h"

namespace xstiff {

PngWriteQueue::PngWriteQueue(const PngOptions& options, int workers, size_t capacity)
    : options_(options),
      capacity_(capacity < 1 ? 1 : capacity),
      worker_count_(workers < 1 ? 1 : static_cast<size_t>(workers)) {
  if (workers < 1) throw InputError("PngWriteQueue needs at least one worker");
  for (int i = 0; i < workers; ++i) workers_.emplace_back(&PngWriteQueue::Work, this);
}

PngWriteQueue::~PngWriteQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

Image PngWriteQueue::TakeBuffer() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (spare_.empty()) return Image();
  Image image = std::move(spare_.back());
  spare_.pop_back();
  return image;
}

void PngWriteQueue::Push(std::string path, Image image) { Push(std::move(path), std::move(image), nullptr); }

void PngWriteQueue::Push(std::string path, Image image, std::function<void(Image&)> finish) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return jobs_.size() < capacity_ || error_; });
  RethrowLocked();
  jobs_.push_back({std::move(path), std::move(image), std::move(finish)});
  lock.unlock();
  changed_.notify_all();
}

void PngWriteQueue::Finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return (jobs_.empty() && busy_ == 0) || error_; });
  RethrowLocked();
}

size_t PngWriteQueue::Written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

void PngWriteQueue::RethrowLocked() {
  if (error_) std::rethrow_exception(error_);
}

void PngWriteQueue::Work() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return !jobs_.empty() || stopping_; });
    if (jobs_.empty()) return;  // stopping and drained
    auto job = std::move(jobs_.front());
    jobs_.pop_front();
    ++busy_;
    lock.unlock();
    changed_.notify_all();  // a slot is free for Push

    // encode and write without the lock: this is the work that overlaps with rendering
    std::exception_ptr error;
    try {
      if (job.finish) job.finish(job.image);
      WritePng(job.path, job.image, options_);
    } catch (...) {
      error = std::current_exception();
    }

    lock.lock();
    --busy_;
    if (error) {
      if (!error_) error_ = error;
      jobs_.clear();  // the run is failing; writing more frames helps nobody
    } else {
      ++written_;
    }
    if (spare_.size() < capacity_ + worker_count_) spare_.push_back(std::move(job.image));
    changed_.notify_all();
  }
}

}  // namespace xstiff
