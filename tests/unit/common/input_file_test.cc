// ReadInputFile (common/input_file.h) on paths that need no file of the test's own: a /proc
// file larger than it says, an empty path and a NUL byte. The FIFOs, devices, folders and
// unreadable files it refuses are made by tests/e2e/input_file_test.cc.
#include "common/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "input_refusal.h"
#include "common/errors.h"
#include "test_support.h"

namespace xstiff {
namespace {

using test::Refusal;  // tests/support/input_refusal.h

TEST(InputFile, EnforcesTheLimitWhileReadingFilesThatReportSizeZero) {
  // /proc files are regular with st_size 0; this one holds well over 64 bytes
  struct stat st {};
  ASSERT_EQ(::stat("/proc/self/maps", &st), 0);
  ASSERT_EQ(st.st_size, 0);
  EXPECT_EQ(Refusal("/proc/self/maps", 64), "/proc/self/maps: the scenario file is more than 64 bytes; the limit is 64 bytes");
  EXPECT_EQ(Refusal("/proc/self/maps", 1 << 20), "");
}

TEST(InputFile, RefusesAnEmptyPathAndAPathWithANulByte) {
  EXPECT_EQ(Refusal(""), "the scenario file path is empty; expected a file name");
  const std::string with_nul("models/a.xml\0.yaml", 18);
  EXPECT_EQ(Refusal(with_nul),
            "the scenario file path 'models/a.xml\\0.yaml' contains a NUL byte (at character 13); expected a file name");
}

}  // namespace
}  // namespace xstiff
