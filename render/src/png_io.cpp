#include "wfsim/render/png_io.hpp"

#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "wfsim/errors.hpp"
#include "wfsim/output_file.hpp"

namespace wfsim::render {
namespace {

// libpng's simplified API reports errors through the image, with no setjmp; this frees what it
// allocated on every path.
class PngImage {
 public:
  PngImage() {
    std::memset(&image_, 0, sizeof image_);
    image_.version = PNG_IMAGE_VERSION;
  }
  ~PngImage() { png_image_free(&image_); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;
  png_image* get() { return &image_; }
  std::string message() const { return image_.message; }

 private:
  png_image image_;
};

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

void writePng(const std::filesystem::path& path, const std::uint8_t* rgba, int width, int height,
              bool fast) {
  const std::string where = path.string();
  OutputFile out(path);
  // libpng writes to a stdio stream; a duplicate descriptor, so that the stream's close leaves the
  // output's own to commit().
  const int fd = ::dup(out.fd());
  File file(fd >= 0 ? ::fdopen(fd, "wb") : nullptr);
  if (!file) {
    if (fd >= 0) ::close(fd);
    throw InputError(where, "cannot write the file");
  }
  PngImage image;
  png_image* img = image.get();
  img->width = static_cast<png_uint_32>(width);
  img->height = static_cast<png_uint_32>(height);
  if (fast) img->flags |= PNG_IMAGE_FLAG_FAST;
  // The frame is opaque: RGB keeps files small. libpng would compose RGBA onto a background when
  // asked to drop alpha, so the channels are copied first.
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t i = 0, n = static_cast<std::size_t>(width) * height; i < n; ++i) {
    std::memcpy(&rgb[i * 3], rgba + i * 4, 3);
  }
  img->format = PNG_FORMAT_RGB;
  const bool ok = png_image_write_to_stdio(img, file.get(), 0, rgb.data(), 0, nullptr) != 0;
  const bool closed = std::fclose(file.release()) == 0;
  if (!ok || !closed) {
    throw InputError(
        where, "cannot write the PNG: " + (ok ? std::string("write failed") : image.message()));
  }
  out.commit();
}

void writePng(const std::filesystem::path& path, const Image& image, bool fast) {
  writePng(path, image.pixels.data(), image.width, image.height, fast);
}

Image readPng(const std::filesystem::path& path) {
  const std::string where = path.string();
  PngImage image;
  png_image* img = image.get();
  if (!png_image_begin_read_from_file(img, where.c_str())) {
    throw InputError(where, "cannot read the PNG: " + image.message());
  }
  img->format = PNG_FORMAT_RGBA;
  Image out(static_cast<int>(img->width), static_cast<int>(img->height));
  if (!png_image_finish_read(img, nullptr, out.pixels.data(), 0, nullptr)) {
    throw InputError(where, "cannot read the PNG: " + image.message());
  }
  return out;
}

}  // namespace wfsim::render
