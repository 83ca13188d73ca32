#pragma once

#include <filesystem>

#include "wfsim/render/image.hpp"

namespace wfsim::render {

// Writes an opaque RGB PNG (alpha dropped) through a temporary file beside `path`, renamed on
// success, so a failure never leaves a half-written file. `fast` trades size for speed (frames).
// Throws InputError when the file cannot be written.
void writePng(const std::filesystem::path& path, const Image& image, bool fast = false);
void writePng(const std::filesystem::path& path, const std::uint8_t* rgba, int width, int height,
              bool fast = false);

// Reads any PNG as RGBA; throws InputError when it is missing or not a PNG.
Image readPng(const std::filesystem::path& path);

}  // namespace wfsim::render
