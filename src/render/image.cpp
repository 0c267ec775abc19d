#include "render/image.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <half.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "util/atomic_file.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#define STBI_WRITE_NO_STDIO
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace sbn::render {

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// OpenEXR output into memory, so the file can be written atomically.
class MemoryStream : public Imf::OStream {
 public:
  MemoryStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    if (pos_ + size_t(n) > bytes.size()) bytes.resize(pos_ + size_t(n));
    std::memcpy(bytes.data() + pos_, c, size_t(n));
    pos_ += size_t(n);
  }
  uint64_t tellp() override { return pos_; }
  void seekp(uint64_t pos) override { pos_ = size_t(pos); }
  std::string bytes;

 private:
  size_t pos_ = 0;
};

}  // namespace

Image read_exr(const std::string& path, uint64_t max_pixels) {
  {
    int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);  // O_NONBLOCK: a FIFO must not hang us
    if (fd < 0) throw std::runtime_error(path + ": cannot open file");
    struct stat st;
    unsigned char magic[4] = {0, 0, 0, 0};
    bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    bool read_magic = regular && ::read(fd, magic, 4) == 4;
    ::close(fd);
    if (!regular) throw std::runtime_error(path + ": not a regular file");
    if (!read_magic || magic[0] != 0x76 || magic[1] != 0x2f || magic[2] != 0x31 || magic[3] != 0x01)
      throw std::runtime_error(path + ": not an OpenEXR file (bad magic number)");
  }
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const int64_t w = int64_t(dw.max.x) - dw.min.x + 1, h = int64_t(dw.max.y) - dw.min.y + 1;
    if (w <= 0 || h <= 0 || w > 65536 || h > 65536) throw std::runtime_error(path + ": bad data window");
    if (uint64_t(w) * uint64_t(h) > max_pixels)
      throw std::runtime_error(path + ": declares " + std::to_string(w) + " x " + std::to_string(h) +
                               " pixels, more than the limit of " + std::to_string(max_pixels) + " (--max-pixels)");
    const Imf::ChannelList& ch = file.header().channels();
    bool rgb = ch.findChannel("R") && ch.findChannel("G") && ch.findChannel("B");
    bool grey = !rgb && ch.findChannel("Y");
    if (!rgb && !grey) throw std::runtime_error(path + ": no R, G, B (or Y) channels");
    for (const char* name : {"R", "G", "B", "Y"})
      if (const Imf::Channel* c = ch.findChannel(name); c && (c->xSampling != 1 || c->ySampling != 1))
        throw std::runtime_error(path + ": subsampled channels are not supported");
    Image img(uint32_t(w), uint32_t(h), 3);
    Imf::FrameBuffer fb;
    const size_t xs = sizeof(float) * 3, ys = xs * size_t(w);
    char* base = reinterpret_cast<char*>(img.data.data()) - (int64_t(dw.min.x) + int64_t(dw.min.y) * w) * int64_t(xs);
    const char* names[3] = {"R", "G", "B"};
    for (int c = 0; c < (rgb ? 3 : 1); ++c)
      fb.insert(rgb ? names[c] : "Y", Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xs, ys));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    if (grey)
      for (size_t p = 0; p < img.data.size(); p += 3) img.data[p + 1] = img.data[p + 2] = img.data[p];
    for (size_t i = 0; i < img.data.size(); ++i)
      if (!std::isfinite(img.data[i])) {
        size_t p = i / 3;
        throw std::runtime_error(path + ": pixel (" + std::to_string(p % size_t(w)) + ", " +
                                 std::to_string(p / size_t(w)) + ") is not finite");
      }
    return img;
  } catch (const std::runtime_error&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": cannot read OpenEXR file (" + one_line(e.what()) + ")");
  }
}

std::string environment_problem(const Image& env) {
  for (size_t i = 0; i < env.data.size(); ++i)
    if (!(env.data[i] >= 0.0f && env.data[i] <= 1e30f)) {
      size_t p = i / env.channels;
      return "texel (" + std::to_string(p % env.width) + ", " + std::to_string(p / env.width) + ") has radiance " +
             std::to_string(env.data[i]) + " (an environment needs 0 to 1e30)";
    }
  return "";
}

void write_exr(const Image& image, const std::string& path, bool half) {
  write_file_atomically(path, encode_exr(image, half));
}

std::string encode_exr(const Image& image, bool half) {
  if (image.channels != 3) throw std::invalid_argument("write_exr: needs an RGB image");
  MemoryStream out;
  {
    Imf::Header header(int(image.width), int(image.height));
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::PixelType type = half ? Imf::HALF : Imf::FLOAT;
    for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(type));
    Imf::OutputFile file(out, header);
    Imf::FrameBuffer fb;
    std::vector<::half> h;
    if (half) {
      h.resize(image.data.size());
      for (size_t i = 0; i < h.size(); ++i) h[i] = ::half(image.data[i]);
    }
    const size_t es = half ? sizeof(::half) : sizeof(float);
    char* base =
        half ? reinterpret_cast<char*>(h.data()) : reinterpret_cast<char*>(const_cast<float*>(image.data.data()));
    for (int c = 0; c < 3; ++c)
      fb.insert(c == 0   ? "R"
                : c == 1 ? "G"
                         : "B",
                Imf::Slice(type, base + size_t(c) * es, es * 3, es * 3 * image.width));
    file.setFrameBuffer(fb);
    file.writePixels(int(image.height));
  }
  return out.bytes;
}

float tone_map(float linear, float exposure) {
  float x = std::max(0.0f, linear * exposure);
  x = x / (1.0f + x);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

std::vector<float> tone_mapped_luma(const Image& image, float exposure) {
  if (image.channels != 3) throw std::invalid_argument("tone_mapped_luma: needs an RGB image");
  std::vector<float> y(size_t(image.width) * image.height);
  for (size_t i = 0; i < y.size(); ++i)
    y[i] = 0.2126f * tone_map(image.data[3 * i], exposure) + 0.7152f * tone_map(image.data[3 * i + 1], exposure) +
           0.0722f * tone_map(image.data[3 * i + 2], exposure);
  return y;
}

namespace {
void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
}
}  // namespace

std::string encode_png_rgba8(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba) {
  std::string out;
  if (!stbi_write_png_to_func(append_bytes, &out, int(width), int(height), 4, rgba.data(), int(width * 4)))
    throw std::runtime_error("PNG encoding failed");
  return out;
}

std::string encode_png_rgb8(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgb) {
  std::string out;
  if (!stbi_write_png_to_func(append_bytes, &out, int(width), int(height), 3, rgb.data(), int(width * 3)))
    throw std::runtime_error("PNG encoding failed");
  return out;
}

void write_png(const Image& image, const std::string& path, float exposure) {
  write_file_atomically(path, encode_png(image, exposure));
}

std::string encode_png(const Image& image, float exposure) {
  if (image.channels != 3) throw std::invalid_argument("write_png: needs an RGB image");
  std::vector<uint8_t> px(image.data.size());
  for (size_t i = 0; i < px.size(); ++i)
    px[i] = uint8_t(std::lround(std::clamp(tone_map(image.data[i], exposure), 0.0f, 1.0f) * 255.0f));
  return encode_png_rgb8(image.width, image.height, px);
}

Image side_by_side(const std::vector<Image>& images, uint32_t gap, float background) {
  if (images.empty()) return Image();
  uint32_t h = images[0].height, c = images[0].channels, w = 0;
  for (const Image& i : images) {
    if (i.height != h || i.channels != c) throw std::invalid_argument("side_by_side: images differ in height");
    w += i.width;
  }
  w += gap * uint32_t(images.size() - 1);
  Image out(w, h, c);
  std::fill(out.data.begin(), out.data.end(), background);
  uint32_t x0 = 0;
  for (const Image& i : images) {
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < i.width; ++x)
        for (uint32_t k = 0; k < c; ++k) out.at(x0 + x, y, k) = i.at(x, y, k);
    x0 += i.width + gap;
  }
  return out;
}

}  // namespace sbn::render
