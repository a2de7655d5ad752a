// ReadInputFile (common/input_file.h): every kind of path that is not a small regular text file
// is refused with its path and what it is, without blocking (a FIFO with no writer would block
// a plain open forever: these tests would hang, not fail, if the reader regressed; ctest's
// timeout then reports them). Paths that need no file of the test's own:
// tests/unit/common/input_file_test.cc.
#include "common/input_file.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <regex>

#include "input_refusal.h"
#include "common/errors.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

using test::Refusal;  // tests/support/input_refusal.h

TEST(InputFile, ReadsARegularFileWhole) {
  const fs::path dir = test::TempDir("input_regular");
  test::WriteText(dir / "a.yaml", "duration: 1\n");
  EXPECT_EQ(ReadInputFile({(dir / "a.yaml").string(), "scenario file", 1 << 20, InputContent::kText}),
            "duration: 1\n");
  // exactly at the limit is allowed, one byte over is not
  test::WriteText(dir / "b.yaml", std::string(100, 'x'));
  EXPECT_EQ(Refusal((dir / "b.yaml").string(), 100), "");
  EXPECT_EQ(Refusal((dir / "b.yaml").string(), 99),
            (dir / "b.yaml").string() + ": the scenario file is 100 bytes; the limit is 99 bytes");
}

TEST(InputFile, RefusesAFifoWithoutBlocking) {
  const fs::path dir = test::TempDir("input_fifo");
  const fs::path fifo = dir / "pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(Refusal(fifo.string()), fifo.string() + ": the scenario file is a FIFO (named pipe); expected a regular file");
}

TEST(InputFile, RefusesDevicesWithoutReadingThem) {
  // /dev/zero never ends, /dev/null is empty: both are character devices, refused before open
  EXPECT_EQ(Refusal("/dev/zero"), "/dev/zero: the scenario file is a character device; expected a regular file");
  EXPECT_EQ(Refusal("/dev/null"), "/dev/null: the scenario file is a character device; expected a regular file");
  // through a symlink the target's kind counts
  const fs::path dir = test::TempDir("input_device_link");
  fs::create_symlink("/dev/zero", dir / "zero.yaml");
  EXPECT_EQ(Refusal((dir / "zero.yaml").string()),
            (dir / "zero.yaml").string() + ": the scenario file is a character device; expected a regular file");
}

TEST(InputFile, RefusesADirectoryASocketAndASymlinkLoop) {
  const fs::path dir = test::TempDir("input_kinds");
  EXPECT_EQ(Refusal(dir.string()), dir.string() + ": the scenario file is a directory; expected a regular file");

  const fs::path socket_path = dir / "s.sock";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::snprintf(address.sun_path, sizeof address.sun_path, "%s", socket_path.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  EXPECT_EQ(Refusal(socket_path.string()), socket_path.string() + ": the scenario file is a socket; expected a regular file");
  ::close(fd);

  fs::create_symlink(dir / "b", dir / "a");
  fs::create_symlink(dir / "a", dir / "b");
  EXPECT_EQ(Refusal((dir / "a").string()),
            (dir / "a").string() +
                ": the scenario file cannot be opened: too many levels of symbolic links (a symlink loop?)");
}

TEST(InputFile, NamesAMissingFileAndAMissingFolder) {
  const fs::path dir = test::TempDir("input_missing");
  EXPECT_EQ(Refusal((dir / "nope.yaml").string()), (dir / "nope.yaml").string() + ": the scenario file does not exist");
  test::WriteText(dir / "file", "x");
  EXPECT_EQ(Refusal((dir / "file" / "a.yaml").string()),
            (dir / "file" / "a.yaml").string() + ": the scenario file cannot be opened: a part of the path is not a folder");
}

TEST(InputFile, NamesAnUnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads any file: EACCES cannot happen";
  const fs::path dir = test::TempDir("input_unreadable");
  test::WriteText(dir / "secret.yaml", "x");
  fs::permissions(dir / "secret.yaml", fs::perms::none);
  EXPECT_EQ(Refusal((dir / "secret.yaml").string()),
            (dir / "secret.yaml").string() + ": the scenario file cannot be read: permission denied");
}

TEST(InputFile, RefusesANulByteInTextWithItsLineAndColumn) {
  const fs::path dir = test::TempDir("input_nul");
  test::WriteText(dir / "a.yaml", std::string("model: a.xml\nname: ab\0cd\n", 25));
  EXPECT_EQ(Refusal((dir / "a.yaml").string()),
            (dir / "a.yaml").string() + ":2:9: the scenario file contains a NUL byte; expected text");
  // binary content (meshes) may hold any byte
  EXPECT_EQ(Refusal((dir / "a.yaml").string(), 1 << 20, InputContent::kBinary), "");
}

}  // namespace
}  // namespace xstiff
