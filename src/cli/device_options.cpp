#include "cli/device_options.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "device/vk_check.h"

namespace sbn {

const char* const kDeviceHelp =
    "  --device NAME|INDEX  Vulkan device (default: lavapipe if present, else the first discrete GPU)\n"
    "  --list-devices       print the Vulkan devices and exit\n"
    "  --validation         enable VK_LAYER_KHRONOS_validation (also SBN_VALIDATION=1)\n";

void add_device_options(std::set<std::string>& options, std::set<std::string>& flags) {
  options.insert("device");
  flags.insert("list-devices");
  flags.insert("validation");
}

bool answered_help_or_devices(const Args& args, const char* help) {
  if (args.has("help")) {
    std::printf("%s%s", help, kDeviceHelp);
    return true;
  }
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  if (args.has("list-devices")) {
    Instance instance(false);
    std::printf("%s", describe_devices(instance).c_str());
    return true;
  }
  return false;
}

DeviceSession open_device(const Args& args) {
  const char* env = std::getenv("SBN_VALIDATION");
  bool validation = args.has("validation") || (env && std::strcmp(env, "1") == 0);
  DeviceSession s;
  s.instance = std::make_unique<Instance>(validation);
  s.device = std::make_unique<Device>(*s.instance, args.get("device", ""));
  return s;
}

int run_tool(const char* tool, int (*body)(int, char**), int argc, char** argv) {
  ignore_write_signals();
  try {
    int rc = body(argc, argv);
    if (int errors = Instance::process_validation_errors()) {
      std::fprintf(stderr, "%s: %d Vulkan validation error(s)\n", tool, errors);
      return 1;
    }
    return finish_stdout(tool, rc);
  } catch (const VulkanError& e) {
    std::fprintf(stderr, "%s: Vulkan error: %s\n", tool, e.what());
    return 1;
  } catch (const std::exception& e) {  // UsageError, NoDeviceError, bad input, I/O
    std::fprintf(stderr, "%s: %s\n", tool, e.what());
    return 2;
  }
}

}  // namespace sbn
