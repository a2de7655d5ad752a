#include "render/png_io.h"

#include <unistd.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <png.h>
#include <zlib.h>

#include "common/errors.h"
#include "record/atomic_file.h"

namespace xstiff {
namespace {

int LibpngFilter(PngFilter filter) {
  switch (filter) {
    case PngFilter::kNone: return PNG_FILTER_NONE;
    case PngFilter::kSub: return PNG_FILTER_SUB;
    case PngFilter::kUp: return PNG_FILTER_UP;
    case PngFilter::kPaeth: return PNG_FILTER_PAETH;
    case PngFilter::kAdaptive: return PNG_ALL_FILTERS;
  }
  return PNG_FILTER_NONE;
}

void AppendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

// libpng reports errors by longjmp; keep it inside one C-style function with only trivially
// destructible locals so no C++ destructor is skipped. Returns false on a libpng error.
bool EncodeInto(const Image& image, const PngOptions& options, std::vector<std::uint8_t>* out,
                char* message, size_t message_size) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    std::snprintf(message, message_size, "libpng failed while encoding");
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_set_write_fn(png, out, AppendBytes, nullptr);
  png_set_compression_level(png, options.level);
  png_set_compression_strategy(png, options.strategy == PngStrategy::kRle ? Z_RLE
                                                                           : Z_DEFAULT_STRATEGY);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, LibpngFilter(options.filter));
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  const size_t stride = static_cast<size_t>(3) * image.width;
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, const_cast<png_bytep>(&image.rgb[y * stride]));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::vector<std::uint8_t> EncodePng(const Image& image, const PngOptions& options) {
  XSTIFF_CHECK(image.width > 0 && image.height > 0 &&
               image.rgb.size() == static_cast<size_t>(3) * image.width * image.height);
  if (options.level < 0 || options.level > 9) {
    throw InputError("PNG compression level must be 0..9");
  }
  std::vector<std::uint8_t> bytes;
  bytes.reserve(image.rgb.size() / 2);
  char message[128] = "libpng could not allocate its encoder";
  if (!EncodeInto(image, options, &bytes, message, sizeof(message))) {
    throw RunError(message);
  }
  return bytes;
}

void WritePng(const std::string& path, const Image& image, const PngOptions& options) {
  const std::vector<std::uint8_t> bytes = EncodePng(image, options);
  WriteFileAtomic(path, std::string(bytes.begin(), bytes.end()));
}

Image ReadPng(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw RunError("cannot read PNG " + path + ": " + png.message);
  }
  png.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw RunError("cannot decode PNG " + path + ": " + message);
  }
  return image;
}

void CheckWritableFolder(const std::string& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) {
    throw RunError("cannot create output folder " + folder + ": " + error.message() +
                             "; choose a writable output folder.");
  }
  // creating the folder can succeed on a read-only mount; only a real file proves writability
  const std::string probe = folder + "/.xstiff_write_probe." + std::to_string(getpid());
  std::FILE* file = std::fopen(probe.c_str(), "wb");
  if (!file) {
    throw RunError("output folder " + folder + " is not writable: " +
                             std::strerror(errno) + "; choose a writable output folder.");
  }
  std::fclose(file);
  std::remove(probe.c_str());
}

}  // namespace xstiff
