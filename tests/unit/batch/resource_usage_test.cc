// Process resource readings (batch/resource_usage.h) and the GL context counter they are reported with.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <unistd.h>

#include <iostream>
#include <thread>
#include <vector>

#include "batch/resource_usage.h"
#include "render/gl_context.h"
#include "test_support.h"

namespace xstiff {
namespace {

TEST(ResourceUsage, OpeningAFileRaisesTheFdCountByOneAndClosingItRestoresIt) {
  const int before = ReadProcessResources().open_fds;
  ASSERT_GT(before, 2);  // stdin, stdout, stderr at least
  const int fd = ::open("/proc/self/status", O_RDONLY);
  ASSERT_GE(fd, 0);
  EXPECT_EQ(ReadProcessResources().open_fds, before + 1);
  ::close(fd);
  EXPECT_EQ(ReadProcessResources().open_fds, before);
}

TEST(ResourceUsage, TouchedMemoryShowsInRssAndThePeak) {
  const ProcessResources before = ReadProcessResources();
  ASSERT_GT(before.rss_kib, 0);
  ASSERT_GE(before.hwm_kib, before.rss_kib);
  std::vector<char> block(64 << 20, 1);  // 64 MiB, every page written
  const ProcessResources during = ReadProcessResources();
  EXPECT_GE(during.rss_kib - before.rss_kib, 60 << 10) << block[block.size() / 2];
  EXPECT_GE(during.hwm_kib, during.rss_kib);
  block = std::vector<char>();
  // a peak stays a peak; the kernel's RSS counters are per-thread caches synced lazily (a few
  // hundred KiB either way), so the comparison allows 1 MiB of slack
  EXPECT_GE(ReadProcessResources().hwm_kib, during.rss_kib - 1024);
}

// A thread's context is counted when made and when its thread ends.
TEST(ResourceUsage, GlContextCounterSeesAThreadContextComeAndGo) {
  const GlContext::Counts before = GlContext::ProcessCounts();
  bool made = false;
  std::thread([&] {
    try {
      GlContext::ForThread();
      made = true;
    } catch (const std::exception& e) {
      std::cerr << "no GL here: " << e.what() << "\n";
    }
  }).join();
  if (!made) GTEST_SKIP() << "no headless GL context in this environment";
  const GlContext::Counts after = GlContext::ProcessCounts();
  EXPECT_EQ(after.created - before.created, 1);
  EXPECT_EQ(after.live(), before.live());
}

}  // namespace
}  // namespace xstiff
