// PNG encoding and decoding with libpng, and atomic file writes.
//
// Encoding dominates the frame cost on the software renderer (measured: libpng level 6
// ~30 ms per 1280x720 frame, level 1 without filtering ~6 ms, files ~2x larger), so the
// compression level and row filter are explicit choices here, not libpng's defaults.
// Output bytes depend only on the pixels and these options: no time or text chunks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/image.h"

namespace xstiff {

enum class PngFilter { kNone, kSub, kUp, kPaeth, kAdaptive };
// zlib strategy: kRle only finds runs (distance 1), which is fast and suits rendered frames'
// flat background and panels; kDefault searches for any repeat.
enum class PngStrategy { kDefault, kRle };

struct PngOptions {
  // zlib level 0..9 and row filter, chosen from BM_PngEncode (bench/render_bench.cc) on a 1280x720
  // frame: level 1 unfiltered 4.8 ms / 70 kB; level 6 Paeth 13.8 ms / 41 kB; libpng's
  // default (6, adaptive) 30 ms / 42 kB. Frames are intermediate (often turned into a
  // video), so speed first; figures are kept, so size first, and Paeth compresses as
  // well as adaptive filtering in half the time.
  int level = 1;
  PngFilter filter = PngFilter::kNone;
  PngStrategy strategy = PngStrategy::kDefault;

  static PngOptions Frames() { return {1, PngFilter::kNone, PngStrategy::kDefault}; }
  static PngOptions Figures() { return {6, PngFilter::kPaeth, PngStrategy::kDefault}; }
};

std::vector<std::uint8_t> EncodePng(const Image& image, const PngOptions& options);

// Encodes and writes through record/atomic_file (temporary name, fsync, rename), so a
// reader or a crash never sees a half-written PNG. Throws RunError naming the path.
void WritePng(const std::string& path, const Image& image, const PngOptions& options);

// Reads an 8-bit RGB(A) PNG back; throws std::runtime_error if it cannot.
Image ReadPng(const std::string& path);

// Throws a how-to-fix error unless `folder` exists (it is created) and accepts a file.
void CheckWritableFolder(const std::string& folder);

}  // namespace xstiff
