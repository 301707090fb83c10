#include "run/interrupts.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <initializer_list>

namespace jam::campaign {

namespace {

// Set in a signal handler on whichever thread the signal lands, read by the others.
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler needs a lock-free flag");
pid_t launcher = 0;

extern "C" void on_interrupt(int) {
  interrupted.store(true);
}

}  // namespace

void catch_interrupts() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (const int signal : {SIGTERM, SIGUSR1, SIGINT}) {
    sigaction(signal, &action, nullptr);
  }
  // The terminal closed: stop as for SIGTERM rather than die without a checkpoint, unless the
  // run was started to outlive it (nohup ignores SIGHUP, and so does this process then).
  struct sigaction hangup {};
  sigaction(SIGHUP, nullptr, &hangup);
  if (hangup.sa_handler != SIG_IGN) {
    sigaction(SIGHUP, &action, nullptr);
  }
}

bool interrupt_requested() {
  return interrupted.load();
}

void remember_launcher() {
  launcher = getppid();
}

bool launcher_lost() {
  return launcher != 0 && getppid() != launcher;
}

}  // namespace jam::campaign
