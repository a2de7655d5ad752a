#include "render/frame_font.h"

#include <cstdlib>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "common/errors.h"

namespace xstiff {
namespace {

// Debian's fonts-dejavu-core (a dependency of fontconfig, so present wherever PLplot is)
const char* const kFontPaths[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                  "/usr/share/fonts/dejavu/DejaVuSans.ttf"};

// UTF-8 to code points; a malformed byte becomes '?' (labels are ours, never user bytes)
std::vector<char32_t> CodePoints(const std::string& s) {
  std::vector<char32_t> out;
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (extra < 0 || i + extra >= s.size() + (extra == 0 ? 1 : 0)) {  // bad lead byte, or cut short
      out.push_back('?');
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.push_back(cp);
    i += extra + 1;
  }
  return out;
}

}  // namespace

struct FrameFont::Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int px = 0;  // size the face is set to
};

FrameFont::FrameFont() : face_(std::make_unique<Face>()) {
  if (FT_Init_FreeType(&face_->library) != 0) throw RunError("FreeType could not be initialised");
  std::vector<std::string> paths;
  if (const char* env = std::getenv("XSTIFF_FONT")) paths.push_back(env);
  for (const char* p : kFontPaths) paths.push_back(p);
  for (const std::string& p : paths) {
    if (FT_New_Face(face_->library, p.c_str(), 0, &face_->face) == 0) return;
  }
  FT_Done_FreeType(face_->library);
  throw RunError("no font for the frame panels: install the Debian package fonts-dejavu-core "
                 "(DejaVuSans.ttf) or point XSTIFF_FONT at a .ttf file");
}

FrameFont::~FrameFont() {
  FT_Done_Face(face_->face);
  FT_Done_FreeType(face_->library);
}

FrameFont::Metrics FrameFont::MetricsOf(int px) {
  auto it = metrics_.find(px);
  if (it != metrics_.end()) return it->second;
  if (face_->px != px) {
    FT_Set_Pixel_Sizes(face_->face, 0, px);
    face_->px = px;
  }
  const FT_Size_Metrics& sm = face_->face->size->metrics;  // 26.6 fixed point
  Metrics m;
  m.ascender = static_cast<int>((sm.ascender + 63) >> 6);
  m.line = m.ascender + static_cast<int>((-sm.descender + 63) >> 6);
  return metrics_[px] = m;
}

const FrameFont::Glyph& FrameFont::GlyphOf(char32_t c, int px) {
  auto it = glyphs_.find({px, c});
  if (it != glyphs_.end()) return it->second;
  if (face_->px != px) {
    FT_Set_Pixel_Sizes(face_->face, 0, px);
    face_->px = px;
  }
  Glyph g;
  if (FT_Load_Char(face_->face, c, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) == 0) {
    const FT_GlyphSlot slot = face_->face->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.width = static_cast<int>(bm.width);
    g.rows = static_cast<int>(bm.rows);
    g.advance = static_cast<int>((slot->advance.x + 32) >> 6);
    g.coverage.resize(static_cast<size_t>(g.width) * g.rows);
    for (int r = 0; r < g.rows; ++r) {
      for (int k = 0; k < g.width; ++k) g.coverage[r * g.width + k] = bm.buffer[r * bm.pitch + k];
    }
  }
  return glyphs_[{px, c}] = std::move(g);
}

PixelBox FrameFont::Measure(const std::string& text, int px, int x, int y) {
  int width = 0;
  for (char32_t c : CodePoints(text)) width += GlyphOf(c, px).advance;
  return {x, y, x + width, y + MetricsOf(px).line};
}

PixelBox FrameFont::Draw(Image& image, const std::string& text, int px, int x, int y, Rgb colour) {
  const int baseline = y + MetricsOf(px).ascender;
  int pen = x;
  for (char32_t c : CodePoints(text)) {
    const Glyph& g = GlyphOf(c, px);
    for (int r = 0; r < g.rows; ++r) {
      const int iy = baseline - g.top + r;
      if (iy < 0 || iy >= image.height) continue;
      for (int k = 0; k < g.width; ++k) {
        const int ix = pen + g.left + k;
        const int a = g.coverage[r * g.width + k];
        if (ix < 0 || ix >= image.width || a == 0) continue;
        std::uint8_t* p = &image.rgb[3 * (static_cast<size_t>(iy) * image.width + ix)];
        // integer blend: the same bytes on every machine
        p[0] = static_cast<std::uint8_t>((colour.r * a + p[0] * (255 - a) + 127) / 255);
        p[1] = static_cast<std::uint8_t>((colour.g * a + p[1] * (255 - a) + 127) / 255);
        p[2] = static_cast<std::uint8_t>((colour.b * a + p[2] * (255 - a) + 127) / 255);
      }
    }
    pen += g.advance;
  }
  return {x, y, pen, y + MetricsOf(px).line};
}

FrameFont& ThreadFrameFont() {
  thread_local FrameFont font;
  return font;
}

}  // namespace xstiff
