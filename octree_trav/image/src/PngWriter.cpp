#include "octree_trav/image/PngWriter.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <vector>

#include "octree_trav/util/AtomicFile.h"

namespace octotrav::image {

namespace {

// libpng reports errors by longjmp; nothing with a destructor lives between setjmp and the
// calls that may jump, so the jump is safe.
Status writePngFile(const RgbaImage& img, const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return Status::io("writePng: cannot open '" + path + "' for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return Status::io("writePng: libpng could not allocate its structures");
  }
  std::vector<png_bytep> rows(img.height());
  for (uint32_t y = 0; y < img.height(); ++y) {
    rows[y] =
        const_cast<png_bytep>(img.bytes().data() + static_cast<std::size_t>(y) * img.width() * 4);
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return Status::io("writePng: libpng failed writing '" + path + "'");
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, img.width(), img.height(), 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  const bool closed = std::fclose(f) == 0;
  if (!closed) return Status::io("writePng: cannot close '" + path + "'");
  return Status::ok();
}

}  // namespace

Status writePng(const RgbaImage& img, const std::string& path) {
  if (img.empty()) return Status::invalid("writePng: the image for '" + path + "' is empty");
  return util::writeFileAtomically(
      path, "PNG", [&img](const std::string& temp) { return writePngFile(img, temp); });
}

}  // namespace octotrav::image
