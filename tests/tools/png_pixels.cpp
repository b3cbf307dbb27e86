// png-pixels: what a PNG file holds, read through libpng's own reading
// interface, apart from alta's writer, for the expected outputs of the
// cases and tests that check pictures (tests/cases/png-*).
//
//   build/tests/png-pixels FILE            the file's description
//   build/tests/png-pixels FILE X,Y...     pixels
//
// The description is one line each: "size W H", "type rgb" (or rgba,
// gray...), "depth 8", "srgb INTENT" or "srgb none", "gama G" (libpng's
// fixed point, 100000 times the exponent) or "gama none", "chrm yes" or
// "chrm no", then "text KEY (tEXt|zTXt|iTXt): TEXT" per text chunk, in the
// file's order, a newline inside the text written as "\n". A pixel is
// "X Y R G B A", X from the left and Y from the top as PNG counts them,
// each an 8-bit code (A 255 for a file without alpha).
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <string>
#include <vector>

namespace {

std::string escaped(const char* text, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i)
    s += text[i] == '\n' ? std::string("\\n") : std::string(1, text[i]);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: png-pixels FILE [X,Y...]\n");
    return 64;
  }
  std::FILE* f = std::fopen(argv[1], "rb");
  if (!f) {
    std::fprintf(stderr, "png-pixels: cannot open %s\n", argv[1]);
    return 66;
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  static std::vector<png_bytep> rows;
  static std::vector<std::vector<png_byte>> data;
  if (setjmp(png_jmpbuf(png))) {
    std::fprintf(stderr, "png-pixels: libpng could not read %s\n", argv[1]);
    return 65;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  const int type = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
  // Every pixel as 8-bit RGBA.
  if (depth == 16) png_set_strip_16(png);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (!(type & PNG_COLOR_MASK_ALPHA)) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  data.assign(h, std::vector<png_byte>(static_cast<std::size_t>(w) * 4));
  for (auto& r : data) rows.push_back(r.data());
  png_read_image(png, rows.data());
  png_read_end(png, info);
  std::fclose(f);

  if (argc == 2) {
    std::printf("size %u %u\n", w, h);
    const char* name = type == PNG_COLOR_TYPE_RGB          ? "rgb"
                       : type == PNG_COLOR_TYPE_RGB_ALPHA  ? "rgba"
                       : type == PNG_COLOR_TYPE_GRAY       ? "gray"
                       : type == PNG_COLOR_TYPE_GRAY_ALPHA ? "gray-alpha"
                                                           : "palette";
    std::printf("type %s\ndepth %d\n", name, depth);
    int intent = 0;
    if (png_get_sRGB(png, info, &intent))
      std::printf("srgb %d\n", intent);
    else
      std::printf("srgb none\n");
    png_fixed_point gamma = 0;
    if (png_get_gAMA_fixed(png, info, &gamma))
      std::printf("gama %d\n", static_cast<int>(gamma));
    else
      std::printf("gama none\n");
    std::printf("chrm %s\n", png_get_valid(png, info, PNG_INFO_cHRM) ? "yes" : "no");
    png_textp text = nullptr;
    const int n = png_get_text(png, info, &text, nullptr);
    for (int k = 0; k < n; ++k) {
      const int c = text[k].compression;
      const char* kind = c == PNG_TEXT_COMPRESSION_NONE   ? "tEXt"
                         : c == PNG_TEXT_COMPRESSION_zTXt ? "zTXt"
                                                          : "iTXt";
      const std::size_t length = c > 0 ? text[k].itxt_length : text[k].text_length;
      std::printf("text %s (%s): %s\n", text[k].key, kind, escaped(text[k].text, length).c_str());
    }
  }
  for (int a = 2; a < argc; ++a) {
    long x = -1, y = -1;
    if (std::sscanf(argv[a], "%ld,%ld", &x, &y) != 2 || x < 0 || y < 0 ||
        x >= static_cast<long>(w) || y >= static_cast<long>(h)) {
      std::fprintf(stderr, "png-pixels: no pixel %s in a %u x %u image\n", argv[a], w, h);
      return 64;
    }
    const png_byte* p = &data[static_cast<std::size_t>(y)][static_cast<std::size_t>(x) * 4];
    std::printf("%ld %ld %d %d %d %d\n", x, y, p[0], p[1], p[2], p[3]);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return 0;
}
