// Overlay text drawn into the read-back image with FreeType (DejaVu Sans Mono
// of fonts-dejavu-core), after the render, so that it costs no GPU time.
#include <ft2build.h>
#include FT_FREETYPE_H

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "base/units.h"
#include "viz/viz.h"

namespace mrknee::viz {

namespace {

std::string fontPath() {
  if (const char* env = std::getenv("MRKNEE_FONT")) return env;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";  // Debian's fonts-dejavu-core
}

// One FreeType library and face for the process (the program draws from one thread).
class Font {
 public:
  Font() {
    const std::string path = fontPath();
    if (FT_Init_FreeType(&library_)) throw std::runtime_error("viz: FreeType does not initialise");
    if (FT_New_Face(library_, path.c_str(), 0, &face_))
      throw std::runtime_error("viz: cannot load the overlay font " + path +
                               " (install fonts-dejavu-core, set MRKNEE_FONT, or use --no-overlay)");
  }
  ~Font() {
    FT_Done_Face(face_);
    FT_Done_FreeType(library_);
  }
  FT_Face face(int pixels) {
    FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(pixels));
    return face_;
  }

 private:
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
};

}  // namespace

namespace {
// About 36 lines fit the height: readable at 1280x720 (20 px) and at 640x480.
int fontPixels(int image_height) { return std::max(11, image_height / 36); }
int lineHeight(int pixels) { return static_cast<int>(std::lround(pixels * 1.3)); }
int textMargin(int pixels) { return pixels / 2 + 4; }
}  // namespace

int overlayHeight(int image_height, size_t lines) {
  const int pixels = fontPixels(image_height);
  // The last line's descenders end within a line height of its top; a margin below.
  return lines == 0 ? 0 : 2 * textMargin(pixels) + static_cast<int>(lines) * lineHeight(pixels);
}

void drawOverlay(Image& image, const std::vector<std::string>& lines) {
  static Font font;
  const int pixels = fontPixels(image.height);
  FT_Face face = font.face(pixels);
  // Dark text on a light background, light on a dark one (the corner pixel tells).
  const uint8_t* corner = image.rgba.data();
  const double luminance = 0.2126 * corner[0] + 0.7152 * corner[1] + 0.0722 * corner[2];
  const uint8_t ink = luminance > 128 ? 20 : 235;
  const int line_height = lineHeight(pixels), margin = textMargin(pixels);
  for (size_t l = 0; l < lines.size(); ++l) {
    int pen_x = margin;
    const int baseline = margin + pixels + static_cast<int>(l) * line_height;
    for (unsigned char ch : lines[l]) {
      if (FT_Load_Char(face, ch, FT_LOAD_RENDER)) continue;
      const FT_GlyphSlot g = face->glyph;
      for (unsigned r = 0; r < g->bitmap.rows; ++r) {
        const int y = baseline - g->bitmap_top + static_cast<int>(r);
        if (y < 0 || y >= image.height) continue;
        for (unsigned c = 0; c < g->bitmap.width; ++c) {
          const int x = pen_x + g->bitmap_left + static_cast<int>(c);
          if (x < 0 || x >= image.width) continue;
          const unsigned coverage = g->bitmap.buffer[r * g->bitmap.pitch + c];
          uint8_t* px = image.rgba.data() + (static_cast<size_t>(y) * image.width + x) * 4;
          for (int k = 0; k < 3; ++k) px[k] = static_cast<uint8_t>((px[k] * (255 - coverage) + ink * coverage) / 255);
        }
      }
      pen_x += static_cast<int>(g->advance.x >> 6);
    }
  }
}

std::vector<std::string> poseOverlay(const Pose& p) {
  return {fmt::format("t = {:.3f} s   {:.1f} % of the gait cycle", p.time_s, p.gait_percent),
          fmt::format("knee {:.1f} deg   reference {:.1f} deg   error {:+.1f} deg", p.knee_rad * kDegPerRad,
                      p.knee_ref_rad * kDegPerRad, (p.knee_rad - p.knee_ref_rad) * kDegPerRad),
          fmt::format("current {:.2f} A", p.current_a)};
}

}  // namespace mrknee::viz
