#pragma once
// Fault injection for the file-writing code, for tests only. Nothing outside a test binary
// can turn it on: there is no environment variable or flag, only set_fault_hook(), which
// production code never calls.
namespace sbn {

// Called before each step of a write with the step's name ("write", "fsync", "exchange",
// ...) and the file it concerns. Returns 0 to go on, or an errno value the step then fails
// with, as if the system call had returned it. It may also end the process (a kill).
using FaultHook = int (*)(const char* step, const char* file);

void set_fault_hook(FaultHook hook);               // nullptr turns injection off
int fault_at(const char* step, const char* file);  // 0 when no hook is set

}  // namespace sbn
