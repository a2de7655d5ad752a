// Text for the 2D layer of video frames (panels, time label, legend), rasterised on the CPU
// with FreeType from DejaVu Sans, so it can be drawn off the render thread (the PNG workers)
// and its boxes are known exactly (the no-overlap test of issue 15).
//
// Glyphs are anti-aliased 8-bit coverage; the same text at the same size gives the same
// pixels on every thread, which keeps frames byte-deterministic.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "render/image.h"

namespace xstiff {

// An axis-aligned box in frame pixels, y counted down from the top row; [x0, x1) x [y0, y1).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int Width() const { return x1 - x0; }
  int Height() const { return y1 - y0; }
  bool Overlaps(const PixelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool Inside(const PixelBox& o) const { return x0 >= o.x0 && y0 >= o.y0 && x1 <= o.x1 && y1 <= o.y1; }
};

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

class FrameFont {
 public:
  // Loads the font file (first found of DejaVu Sans' Debian paths, or $XSTIFF_FONT); throws
  // RunError naming the package (fonts-dejavu-core) if none loads.
  FrameFont();
  ~FrameFont();
  FrameFont(const FrameFont&) = delete;
  FrameFont& operator=(const FrameFont&) = delete;

  // The box `text` takes at pixel size `px` with its top-left corner at (x, y): the width of
  // the advances, the height of the font's line (ascender to descender).
  PixelBox Measure(const std::string& text, int px, int x = 0, int y = 0);
  // Draws `text` with its box's top-left at (x, y), clipped to the image; returns the box.
  PixelBox Draw(Image& image, const std::string& text, int px, int x, int y, Rgb colour);

 private:
  struct Glyph {
    int left = 0, top = 0, width = 0, rows = 0, advance = 0;  // pixels
    std::vector<std::uint8_t> coverage;                       // (rows x width)
  };
  struct Metrics {
    int ascender = 0, line = 0;  // pixels
  };
  const Glyph& GlyphOf(char32_t c, int px);
  Metrics MetricsOf(int px);

  struct Face;
  std::unique_ptr<Face> face_;
  std::map<std::pair<int, char32_t>, Glyph> glyphs_;  // (px, code point)
  std::map<int, Metrics> metrics_;
};

// The calling thread's font (FreeType faces are not shared between threads).
FrameFont& ThreadFrameFont();

}  // namespace xstiff
