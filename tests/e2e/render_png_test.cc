// PNG files: decoding what was written, atomic writes, the write queue and unwritable folders.
// Encoding in memory: tests/unit/render/render_png_test.cc.
#include "render/png_io.h"

#include <unistd.h>

#include <filesystem>
#include <regex>

#include "record/atomic_file.h"
#include "render/png_queue.h"
#include "render_fixture.h"

namespace xstiff {
namespace {

using RenderPngTest = RenderTest;

// Throws E and its message matches `pattern`.
template <typename E, typename F>
void ExpectThrowMatching(F f, const std::string& pattern) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one matching " << pattern;
  } catch (const E& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << e.what();
  }
}

TEST_F(RenderPngTest, RenderedFrameDecodesToTheSamePixels) {
  RenderView view(model_, Swing(0.5), PendulumView());
  const Image image = renderer_->Render(view, 0.4);
  const ScopedFolder scoped("roundtrip");
  const std::string& folder = scoped.Path();
  CheckWritableFolder(folder);
  for (const PngOptions& options : {PngOptions::Frames(), PngOptions::Figures()}) {
    const std::string path = folder + "/frame.png";
    WritePng(path, image, options);
    EXPECT_TRUE(ReadPng(path) == image) << "level " << options.level;
  }
}

TEST_F(RenderPngTest, OddSizedImageRoundTrips) {
  Image image(7, 5);
  for (size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<std::uint8_t>(i * 37);
  const ScopedFolder scoped("odd");
  const std::string& folder = scoped.Path();
  CheckWritableFolder(folder);
  WritePng(folder + "/odd.png", image, PngOptions::Frames());
  EXPECT_TRUE(ReadPng(folder + "/odd.png") == image);
}

TEST_F(RenderPngTest, AtomicWriteLeavesNoTemporaryFile) {
  const ScopedFolder scoped("atomic");
  const std::string& folder = scoped.Path();
  CheckWritableFolder(folder);
  WriteFileAtomic(folder + "/a.bin", "abc");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "a.bin");
  }
  EXPECT_EQ(files, 1);
}

TEST_F(RenderPngTest, UnwritableFolderIsAClearError) {
  // a folder below a regular file cannot be created, even by root
  const ScopedFolder scoped("blocked");
  const std::string& folder = scoped.Path();
  CheckWritableFolder(folder);
  WriteFileAtomic(folder + "/file", "x");
  ExpectThrowMatching<std::runtime_error>([&] { CheckWritableFolder(folder + "/file/frames"); },
                                          "cannot create output folder .*writable");
  ExpectThrowMatching<RunError>([&] { WritePng(folder + "/file/x.png", Image(4, 4), PngOptions::Frames()); },
                                 "cannot create folder .*file");
  ExpectThrowMatching<std::runtime_error>([&] { CheckWritableFolder("/proc/xstiff_frames"); },
                                          "output folder");
}

// The atomic write's rename would replace any non-folder under the final name: a FIFO or a
// device there is refused and stays what it was (as root, a rename onto /dev/null succeeds).
TEST_F(RenderPngTest, AtomicWriteNeverReplacesAFifoOrADevice) {
  const ScopedFolder scoped("atomic_special");
  CheckWritableFolder(scoped.Path());
  const std::string fifo = scoped.Path() + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectThrowMatching<RunError>([&] { WriteFileAtomic(fifo, "x"); }, "cannot write .*fifo: a device, FIFO or socket");
  struct stat after {};
  ASSERT_EQ(::lstat(fifo.c_str(), &after), 0);
  EXPECT_TRUE(S_ISFIFO(after.st_mode));
  ExpectThrowMatching<RunError>([&] { WriteFileAtomic("/dev/null", "x"); }, "cannot write /dev/null");
  ASSERT_EQ(::stat("/dev/null", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode));
}

TEST_F(RenderPngTest, QueueWritesEveryFrameAndReportsErrors) {
  const ScopedFolder scoped("queue");
  const std::string& folder = scoped.Path();
  CheckWritableFolder(folder);
  Image image(64, 32);
  image.rgb[0] = 255;
  {
    PngWriteQueue queue(PngOptions::Frames(), 2, 2);
    for (int k = 0; k < 10; ++k) queue.Push(folder + "/f" + std::to_string(k) + ".png", image);
    queue.Finish();
    EXPECT_EQ(queue.Written(), 10u);
  }
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(ReadPng(folder + "/f" + std::to_string(k) + ".png") == image);

  // missing folders are created, so block the path with a regular file instead
  WriteFileAtomic(folder + "/blocker", "x");
  PngWriteQueue failing(PngOptions::Frames(), 1, 2);
  failing.Push(folder + "/blocker/f.png", image);
  EXPECT_THROW(failing.Finish(), std::runtime_error);
  EXPECT_THROW(failing.Push(folder + "/ok.png", image), std::runtime_error);
}

}  // namespace
}  // namespace xstiff
