#include "octree_trav/image/PngReader.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <vector>

namespace octotrav::image {

namespace {

struct PngFile {
  FILE* f = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngFile() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (f) std::fclose(f);
  }
};

// Everything libpng may jump out of is in this function, which owns no destructors: the
// buffers live in the caller, so a longjmp from a corrupt file leaks nothing.
bool decode(PngFile& p, std::vector<uint8_t>& bytes, std::vector<png_bytep>& rows, uint32_t& w,
            uint32_t& h) {
  if (setjmp(png_jmpbuf(p.png))) return false;
  png_init_io(p.png, p.f);
  png_read_info(p.png, p.info);
  w = png_get_image_width(p.png, p.info);
  h = png_get_image_height(p.png, p.info);
  // Normalise every colour type and depth to 8-bit RGBA.
  png_set_expand(p.png);
  png_set_strip_16(p.png);
  png_set_gray_to_rgb(p.png);
  png_set_add_alpha(p.png, 0xFF, PNG_FILLER_AFTER);
  png_set_interlace_handling(p.png);
  png_read_update_info(p.png, p.info);
  if (png_get_rowbytes(p.png, p.info) != static_cast<png_size_t>(w) * 4) return false;
  bytes.resize(static_cast<std::size_t>(w) * h * 4);
  rows.assign(h, nullptr);
  for (uint32_t y = 0; y < h; ++y) rows[y] = bytes.data() + static_cast<std::size_t>(y) * w * 4;
  png_read_image(p.png, rows.data());
  png_read_end(p.png, nullptr);
  return true;
}

}  // namespace

Result<RgbaImage> readPng(const std::string& path) {
  PngFile p;
  p.f = std::fopen(path.c_str(), "rb");
  if (!p.f) return Status::notFound("readPng: cannot open '" + path + "'");
  unsigned char sig[8] = {0};
  if (std::fread(sig, 1, 8, p.f) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    return Status::badFile("readPng: '" + path + "' is not a PNG file");
  }
  p.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!p.png) return Status::io("readPng: libpng could not allocate its structures");
  p.info = png_create_info_struct(p.png);
  if (!p.info) return Status::io("readPng: libpng could not allocate its structures");
  png_set_sig_bytes(p.png, 8);
  std::vector<uint8_t> bytes;
  std::vector<png_bytep> rows;
  uint32_t w = 0, h = 0;
  if (!decode(p, bytes, rows, w, h)) return Status::badFile("readPng: '" + path + "' is corrupt");
  RgbaImage img(w, h);
  img.mutableBytes() = std::move(bytes);
  return img;
}

}  // namespace octotrav::image
