#include "render/image_decode.h"

#include <jpeglib.h>
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace sbn::render {

namespace {

void check_pixels(uint64_t width, uint64_t height, uint64_t max_pixels, const char* format) {
  if (width == 0 || height == 0) throw std::runtime_error(std::string(format) + " has no pixels");
  if (width * height > max_pixels)  // both are below 2^32: no overflow
    throw std::runtime_error(std::string(format) + " declares " + std::to_string(width) + " x " +
                             std::to_string(height) + " pixels, more than the limit of " + std::to_string(max_pixels) +
                             " (--max-pixels)");
}

// ---- PNG ----

struct PngSource {
  const unsigned char* bytes;
  size_t size, at;
  std::string error;
};

void png_read_bytes(png_structp png, png_bytep out, size_t n) {
  auto* s = static_cast<PngSource*>(png_get_io_ptr(png));
  if (n > s->size - s->at) png_error(png, "file is truncated");
  std::memcpy(out, s->bytes + s->at, n);
  s->at += n;
}

void png_fail(png_structp png, png_const_charp message) {
  static_cast<PngSource*>(png_get_error_ptr(png))->error = message;
  png_longjmp(png, 1);
}

void png_warning_is_error(png_structp png, png_const_charp message) { png_fail(png, message); }

// Everything after setjmp, in a frame of its own: a longjmp out of libpng then skips no
// C++ object's destructor, and no local of the setjmp frame changes after setjmp.
[[gnu::noinline]] void read_png(png_structp png, png_infop info, uint64_t max_pixels, DecodedImage* out,
                                std::vector<png_bytep>* rows, std::string* refusal) {
  png_read_info(png, info);
  const uint64_t w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  try {
    check_pixels(w, h, max_pixels, "PNG");
  } catch (const std::runtime_error& e) {
    *refusal = e.what();
    return;
  }
  png_set_expand(png);                                        // palette -> RGB, grey below 8 bits -> 8, tRNS -> alpha
  if (png_get_bit_depth(png, info) == 16) png_set_swap(png);  // little-endian samples
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out->width = uint32_t(w);
  out->height = uint32_t(h);
  out->components = png_get_channels(png, info);
  out->bits = png_get_bit_depth(png, info);
  const size_t row_bytes = png_get_rowbytes(png, info);
  out->pixels.resize(row_bytes * size_t(h));
  rows->resize(size_t(h));
  for (size_t y = 0; y < rows->size(); ++y) (*rows)[y] = out->pixels.data() + y * row_bytes;
  png_read_image(png, rows->data());
}

DecodedImage decode_png(const unsigned char* bytes, size_t size, uint64_t max_pixels) {
  PngSource src{bytes, size, 0, {}};
  DecodedImage out;
  std::vector<png_bytep> rows;
  std::string refusal;  // a limit: refused without an error from libpng
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &src, png_fail, png_warning_is_error);
  if (!png) throw std::runtime_error("PNG decoder: out of memory");
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(src.error.empty() ? "corrupt PNG" : "corrupt PNG: " + src.error);
  }
  png_set_read_fn(png, &src, png_read_bytes);
  png_set_chunk_malloc_max(png, size_t(8) << 20);  // text and ICC chunks are not read into more
  read_png(png, info, max_pixels, &out, &rows, &refusal);
  png_destroy_read_struct(&png, &info, nullptr);
  if (!refusal.empty()) throw std::runtime_error(refusal);
  return out;
}

// ---- JPEG ----

constexpr int kMaxJpegScans = 1000;  // libjpeg-turbo's advice against progressive-scan floods

struct JpegErrors {
  jpeg_error_mgr mgr;
  jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpeg_fail(j_common_ptr c) {
  auto* e = reinterpret_cast<JpegErrors*>(c->err);
  (*c->err->format_message)(c, e->message);
  std::longjmp(e->jump, 1);
}

void jpeg_warning_is_error(j_common_ptr c, int level) {
  if (level < 0) jpeg_fail(c);  // level -1: a warning (corrupt data); others are traces
}

void jpeg_scan_limit(j_common_ptr c) {
  auto* d = reinterpret_cast<j_decompress_ptr>(c);
  if (d->is_decompressor && d->input_scan_number > kMaxJpegScans) {
    auto* e = reinterpret_cast<JpegErrors*>(c->err);
    std::snprintf(e->message, sizeof e->message, "more than %d scans", kMaxJpegScans);
    std::longjmp(e->jump, 1);
  }
}

[[gnu::noinline]] void read_jpeg(jpeg_decompress_struct* cinfo, const unsigned char* bytes, size_t size,
                                 uint64_t max_pixels, DecodedImage* out, std::string* refusal) {
  jpeg_mem_src(cinfo, bytes, static_cast<unsigned long>(size));
  jpeg_read_header(cinfo, TRUE);
  try {
    check_pixels(cinfo->image_width, cinfo->image_height, max_pixels, "JPEG");
  } catch (const std::runtime_error& e) {
    *refusal = e.what();
    return;
  }
  cinfo->out_color_space = cinfo->num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(cinfo);
  out->width = cinfo->output_width;
  out->height = cinfo->output_height;
  out->components = cinfo->output_components;
  out->bits = 8;
  const size_t row_bytes = size_t(out->width) * size_t(out->components);
  out->pixels.resize(row_bytes * out->height);
  while (cinfo->output_scanline < cinfo->output_height) {
    JSAMPROW row = out->pixels.data() + size_t(cinfo->output_scanline) * row_bytes;
    jpeg_read_scanlines(cinfo, &row, 1);
  }
  jpeg_finish_decompress(cinfo);
}

DecodedImage decode_jpeg(const unsigned char* bytes, size_t size, uint64_t max_pixels) {
  jpeg_decompress_struct cinfo;
  JpegErrors errors;
  jpeg_progress_mgr progress;
  DecodedImage out;
  std::string refusal;
  std::memset(&cinfo, 0, sizeof cinfo);
  std::memset(&progress, 0, sizeof progress);
  errors.message[0] = '\0';
  cinfo.err = jpeg_std_error(&errors.mgr);
  errors.mgr.error_exit = jpeg_fail;
  errors.mgr.emit_message = jpeg_warning_is_error;
  if (setjmp(errors.jump)) {
    jpeg_destroy_decompress(&cinfo);
    throw std::runtime_error(std::string("corrupt JPEG: ") + errors.message);
  }
  jpeg_create_decompress(&cinfo);
  progress.progress_monitor = jpeg_scan_limit;
  cinfo.progress = &progress;
  read_jpeg(&cinfo, bytes, size, max_pixels, &out, &refusal);
  jpeg_destroy_decompress(&cinfo);
  if (!refusal.empty()) throw std::runtime_error(refusal);
  return out;
}

}  // namespace

DecodedImage decode_image(const unsigned char* bytes, size_t size, uint64_t max_pixels) {
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  static const unsigned char kJpeg[3] = {0xFF, 0xD8, 0xFF};
  if (size >= 8 && std::memcmp(bytes, kPng, 8) == 0) return decode_png(bytes, size, max_pixels);
  if (size >= 3 && std::memcmp(bytes, kJpeg, 3) == 0) return decode_jpeg(bytes, size, max_pixels);
  throw std::runtime_error("not a PNG or JPEG image");
}

}  // namespace sbn::render
