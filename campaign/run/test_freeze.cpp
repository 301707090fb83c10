#include "run/test_freeze.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace jam::campaign {

namespace {

// N of JAMCAMPAIGN_TEST_FREEZE_AFTER_STEPS, or -1 when it is not set (or not a count).
std::int64_t freeze_after_steps() {
  static const std::int64_t steps = [] {
    const char* text = std::getenv("JAMCAMPAIGN_TEST_FREEZE_AFTER_STEPS");
    if (text == nullptr) {
      return std::int64_t{-1};
    }
    char* end = nullptr;
    const long long n = std::strtoll(text, &end, 10);
    return end != text && *end == '\0' && n >= 0 ? static_cast<std::int64_t>(n) : -1;
  }();
  return steps;
}

std::atomic<std::int64_t> steps_run{0};
std::atomic<bool> claimed{false};

}  // namespace

void count_steps_for_test(std::int64_t steps) {
  steps_run.fetch_add(steps);
}

bool test_freeze_due() {
  const std::int64_t limit = freeze_after_steps();
  const char* marker = std::getenv("JAMCAMPAIGN_TEST_FREEZE_MARKER");
  if (limit < 0 || marker == nullptr || steps_run.load() < limit || claimed.exchange(true)) {
    return false;
  }
  // The first process of the run to create the claim freezes; the others never do.
  const int claim =
      ::open((std::string(marker) + ".claim").c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
  if (claim < 0) {
    return false;
  }
  ::close(claim);
  return true;
}

void freeze_for_test() {
  const std::string marker = std::getenv("JAMCAMPAIGN_TEST_FREEZE_MARKER");
  const std::string partial = marker + ".partial";
  std::ofstream(partial) << ::getpid() << "\n";
  std::rename(partial.c_str(), marker.c_str());  // whole or absent, for a test polling it
  std::raise(SIGSTOP);
}

}  // namespace jam::campaign
