#pragma once
// 8-bit RGB PNG files through libpng.

#include <string>
#include <vector>

namespace tacsim::render {

/// Writes `rgb` (width x height x 3) to `path`; `bottom_up` rows come from OpenGL and are
/// flipped. False and `*error` naming the path on failure.
bool WritePng(const std::string& path, const unsigned char* rgb, int width, int height,
              bool bottom_up, std::string* error);

/// Reads an 8-bit RGB or RGBA PNG into `rgb` (rows top-down, alpha dropped).
bool ReadPng(const std::string& path, std::vector<unsigned char>* rgb, int* width, int* height,
             std::string* error);

}  // namespace tacsim::render
