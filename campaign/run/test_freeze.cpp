#include "run/test_freeze.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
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
std::atomic<bool> frozen{false};

}  // namespace

bool test_freeze_due(std::int64_t slice_steps) {
  const std::int64_t limit = freeze_after_steps();
  if (limit < 0) {
    return false;
  }
  return steps_run.fetch_add(slice_steps) + slice_steps >= limit && !frozen.exchange(true);
}

void freeze_for_test() {
  if (const char* marker = std::getenv("JAMCAMPAIGN_TEST_FREEZE_MARKER")) {
    const std::string partial = std::string(marker) + ".partial";
    std::ofstream(partial) << ::getpid() << "\n";
    std::rename(partial.c_str(), marker);  // whole or absent, for a test polling it
  }
  std::raise(SIGSTOP);
}

}  // namespace jam::campaign
