#pragma once
// Runs `work` in a forked child that SIGKILLs itself when the code reaches the fault point
// `step` (util/fault_point.h), and returns the child's wait status: the kill tests of the
// writers (a scene, an output pair) look at what the kill left behind.
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>

#include "util/fault_point.h"

namespace sbn::test {

template <class Work>
int run_killed_at(const char* step, Work work) {
  static const char* target;
  target = step;
  pid_t child = fork();
  if (child == 0) {
    set_fault_hook([](const char* s, const char*) {
      if (std::strcmp(s, target) == 0) ::kill(getpid(), SIGKILL);
      return 0;
    });
    work();
    _exit(0);
  }
  int status = 0;
  if (waitpid(child, &status, 0) != child) return -1;
  return status;
}

}  // namespace sbn::test
