// sbn-sky: writes the project's procedural sky with a sun as an equirectangular OpenEXR.
#include <cstdio>
#include <string>

#include "cli/args.h"
#include "render/image.h"
#include "render/sky.h"

namespace {

const char* kHelp =
    "usage: sbn-sky --out SKY.exr [options]\n"
    "\n"
    "Writes a procedural sky (blue gradient, aureole, sun disc with a soft limb, uniform\n"
    "ground below the horizon) as an equirectangular RGB OpenEXR (half, ZIP); convention in\n"
    "docs/rendering.md. Same options, same bytes.\n"
    "\n"
    "  --width W --height H   size (default 256 x 128)\n"
    "  --sun-elevation DEG    sun height above the horizon (default 30)\n"
    "  --sun-azimuth DEG      0 = towards -z, 90 = towards +x (default 70)\n"
    "  --sun-radius DEG       angular radius of the disc (default 12)\n"
    "  --sun-irradiance E     irradiance of the disc on a surface facing it (default 6)\n"
    "  --sky X                sky brightness (default 1)\n"
    "  --ground X             ground brightness (default 0.35)\n"
    "  --float                32-bit float channels instead of half\n";

int run(int argc, char** argv) {
  sbn::Args args(
      argc, argv,
      {"out", "width", "height", "sun-elevation", "sun-azimuth", "sun-radius", "sun-irradiance", "sky", "ground"},
      {"help", "float"});
  if (args.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (!args.positional().empty()) throw sbn::UsageError("unexpected argument '" + args.positional()[0] + "'");
  if (!args.has("out")) throw sbn::UsageError("--out SKY.exr is required");
  sbn::render::SkyParams p;
  p.width = unsigned(args.integer("width", p.width, 4, 16384));
  p.height = unsigned(args.integer("height", p.height, 2, 8192));
  p.sun_elevation_deg = args.number("sun-elevation", p.sun_elevation_deg, -90.0, 90.0);
  p.sun_azimuth_deg = args.number("sun-azimuth", p.sun_azimuth_deg, -360.0, 360.0);
  p.sun_radius_deg = args.number("sun-radius", p.sun_radius_deg, 0.01, 44.9);
  p.sun_irradiance = args.number("sun-irradiance", p.sun_irradiance, 0.0, 1e6);
  p.sky_brightness = args.number("sky", p.sky_brightness, 0.0, 1e6);
  p.ground_brightness = args.number("ground", p.ground_brightness, 0.0, 1e6);
  sbn::render::Image sky = sbn::render::procedural_sky(p);
  // A small sun's radiance overflows half floats (65504) into infinity, which readers reject.
  if (!args.has("float"))
    for (float v : sky.data)
      if (v > 65504.0f)
        throw sbn::UsageError("the sun's radiance (" + std::to_string(v) + ") does not fit half floats; add --float");
  sbn::render::write_exr(sky, args.get("out", ""), !args.has("float"));
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_cli("sbn-sky", run, argc, argv); }
