// An 8-bit RGB image with rows stored top-down (PNG order, not OpenGL's bottom-up order).
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace xstiff {

struct Image {
  int width = 0;                  // pixels
  int height = 0;                 // pixels
  std::vector<std::uint8_t> rgb;  // (height x width x 3), row 0 is the top row

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(3) * w * h, 0) {}

  // (x, y) with y counted from the top.
  std::array<std::uint8_t, 3> At(int x, int y) const {
    const std::uint8_t* p = &rgb[3 * (static_cast<size_t>(y) * width + x)];
    return {p[0], p[1], p[2]};
  }
  bool operator==(const Image& other) const {
    return width == other.width && height == other.height && rgb == other.rgb;
  }
};

// True if every pixel has the colour of the first: what a context that draws nothing gives.
inline bool IsUniform(const Image& image) {
  for (size_t i = 3; i < image.rgb.size(); ++i) {
    if (image.rgb[i] != image.rgb[i % 3]) return false;
  }
  return true;
}

// Converts rows read back by mjr_readPixels (bottom-up) into an Image in place.
inline void FlipRows(Image& image) {
  const size_t row = static_cast<size_t>(3) * image.width;
  std::vector<std::uint8_t> tmp(row);
  for (int top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom) {
    std::uint8_t* a = &image.rgb[top * row];
    std::uint8_t* b = &image.rgb[bottom * row];
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

}  // namespace xstiff
