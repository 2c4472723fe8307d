#include "render/png_io.h"

#include <png.h>

#include <cstdio>
#include <cstring>
#include <memory>

namespace tacsim::render {
namespace {

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

bool WritePng(const std::string& path, const unsigned char* rgb, int width, int height,
              bool bottom_up, std::string* error) {
  File file(std::fopen(path.c_str(), "wb"));
  if (!file) {
    *error = "cannot write " + path;
    return false;
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    *error = "libpng cannot start writing " + path;
    return false;
  }
  // libpng reports errors by longjmp; nothing with a destructor lives between here and the end
  if (setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    *error = "libpng failed writing " + path;
    return false;
  }
  png_init_io(png, file.get());
  // speed over size: frames are many and short-lived
  png_set_compression_level(png, 1);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const size_t stride = static_cast<size_t>(width) * 3;
  for (int row = 0; row < height; ++row) {
    const int source = bottom_up ? height - 1 - row : row;
    png_write_row(png, const_cast<png_bytep>(rgb + stride * static_cast<size_t>(source)));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0) {
    *error = "cannot write " + path;
    return false;
  }
  return true;
}

bool ReadPng(const std::string& path, std::vector<unsigned char>* rgb, int* width, int* height,
             std::string* error) {
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) {
    *error = "cannot read " + path + ": " + image.message;
    return false;
  }
  image.format = PNG_FORMAT_RGB;
  rgb->assign(PNG_IMAGE_SIZE(image), 0);
  if (png_image_finish_read(&image, nullptr, rgb->data(), 0, nullptr) == 0) {
    *error = "cannot decode " + path + ": " + image.message;
    png_image_free(&image);
    return false;
  }
  *width = static_cast<int>(image.width);
  *height = static_cast<int>(image.height);
  return true;
}

}  // namespace tacsim::render
