#include "util/fault_point.h"

#include <atomic>

namespace sbn {

namespace {
std::atomic<FaultHook> g_hook{nullptr};
}

void set_fault_hook(FaultHook hook) { g_hook.store(hook); }

int fault_at(const char* step, const char* file) {
  FaultHook hook = g_hook.load();
  return hook ? hook(step, file) : 0;
}

}  // namespace sbn
