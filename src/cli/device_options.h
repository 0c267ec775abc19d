#pragma once
// The device options every Vulkan tool shares: --device NAME|INDEX, --list-devices, --validation.
#include <memory>
#include <set>
#include <string>

#include "cli/args.h"
#include "device/device.h"
#include "device/instance.h"

namespace sbn {

extern const char* const kDeviceHelp;
void add_device_options(std::set<std::string>& options, std::set<std::string>& flags);

// The start every Vulkan tool shares: --help prints `help` and the device options,
// --list-devices prints the devices; either returns true (the tool exits 0). A positional
// argument is a UsageError.
bool answered_help_or_devices(const Args& args, const char* help);

struct DeviceSession {
  std::unique_ptr<Instance> instance;
  std::unique_ptr<Device> device;
};

// Validation is on when --validation is given or SBN_VALIDATION=1 is set (tests set it).
DeviceSession open_device(const Args& args);

// Runs body and maps errors to exit codes, each error printed as one "tool: message" line:
// a Vulkan call that failed (VulkanError) returns 1; every other error (usage, input, no
// device, I/O) returns 2. A run that produced Vulkan validation errors returns 1 even if
// body succeeded.
int run_tool(const char* tool, int (*body)(int, char**), int argc, char** argv);

}  // namespace sbn
