// sbn-compare: SSIM and RMSE of two renders, or a side-by-side PNG of several. No Vulkan.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/args.h"
#include "render/image.h"
#include "render/ssim.h"

namespace {

const char* kHelp =
    "usage: sbn-compare A.exr B.exr [--exposure X]\n"
    "       sbn-compare --montage OUT.png [--gap G] [--crop X,Y,W,H] [--exposure X] A.exr B.exr ...\n"
    "\n"
    "Prints 'ssim S rmse R': S is the mean SSIM (Wang et al. 2004: 11x11 Gaussian window,\n"
    "sigma 1.5, K1 0.01, K2 0.03) of the luma of the tone-mapped images (exposure X, then\n"
    "x/(1+x), then sRGB; the mapping of sbn-render's PNGs), R the RMSE of the linear images\n"
    "over all pixels and channels. --montage writes the tone-mapped images side by side\n"
    "(each cut to the W x H rectangle at X, Y with --crop).\n"
    "Exit codes: 0 ok, 2 bad usage or bad input.\n";

int run(int argc, char** argv) {
  using namespace sbn::render;
  sbn::Args args(argc, argv, {"exposure", "montage", "gap", "crop"}, {"help"});
  if (args.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const float exposure = float(args.number("exposure", 1.0, 0.0, 1e6));
  const auto& files = args.positional();
  if (args.has("montage")) {
    if (files.empty()) throw sbn::UsageError("--montage needs at least one image");
    std::vector<Image> images;
    for (const auto& f : files) images.push_back(read_exr(f));
    if (args.has("crop")) {
      unsigned x, y, w, h;
      char end;
      if (std::sscanf(args.get("crop", "").c_str(), "%u,%u,%u,%u%c", &x, &y, &w, &h, &end) != 4 || w == 0 || h == 0)
        throw sbn::UsageError("--crop wants X,Y,W,H");
      for (auto& img : images) {
        if (x + w > img.width || y + h > img.height) throw sbn::UsageError("--crop reaches outside the image");
        Image c(w, h);
        for (unsigned j = 0; j < h; ++j)
          for (unsigned i = 0; i < w; ++i)
            for (unsigned k = 0; k < 3; ++k) c.at(i, j, k) = img.at(x + i, y + j, k);
        img = std::move(c);
      }
    }
    for (const auto& i : images)
      if (i.height != images[0].height) throw sbn::UsageError("--montage: images differ in height");
    uint32_t gap = uint32_t(args.integer("gap", 4, 0, 1000));
    // The gap is white after tone mapping (a large linear value).
    write_png(side_by_side(images, gap, 1e6f), args.get("montage", ""), exposure);
    return 0;
  }
  if (files.size() != 2) throw sbn::UsageError("needs two images (see --help)");
  Image a = read_exr(files[0]), b = read_exr(files[1]);
  if (a.width != b.width || a.height != b.height)
    throw sbn::UsageError("images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                          " and " + std::to_string(b.width) + "x" + std::to_string(b.height));
  if (a.width < 11 || a.height < 11) throw sbn::UsageError("images must be at least 11 x 11 for SSIM");
  Comparison c = compare(a, b, exposure);
  std::printf("ssim %.6f rmse %.6g\n", c.ssim, c.rmse);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_cli("sbn-compare", run, argc, argv); }
