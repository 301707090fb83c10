#pragma once
/// @file
/// A hook for the tests that interrupt a run at an event rather than at a moment of the clock.
/// With JAMCAMPAIGN_TEST_FREEZE_AFTER_STEPS=N and JAMCAMPAIGN_TEST_FREEZE_MARKER=FILE in the
/// environment, the first job of the run to find, at the end of a slice, that its process has
/// run N steps or more writes its checkpoint (and, in a campaign, its live state), creates FILE
/// (holding the process id) and stops the process (SIGSTOP) inside the job. Once per run: the
/// process that creates FILE.claim first is the one that stops, so a test continuing the run
/// after it is not stopped again. A test then signals, kills or continues it, knowing that a job
/// is under way and has a checkpoint. Without the variables: nothing. jamcampaign and jamjob
/// both have it.

#include <cstdint>

namespace jam::campaign {

/// Counts steps run by this process (every slice, the last of a job too).
void count_steps_for_test(std::int64_t steps);

/// True when the hook is set, this process has run its N steps, and no process of the run has
/// claimed the freeze yet; then this one has.
bool test_freeze_due();

/// Creates the marker file and stops this process until it is continued (SIGCONT).
void freeze_for_test();

}  // namespace jam::campaign
