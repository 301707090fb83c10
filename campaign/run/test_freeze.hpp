#pragma once
/// @file
/// A hook for the tests that interrupt a run at an event rather than at a moment of the clock.
/// With JAMCAMPAIGN_TEST_FREEZE_AFTER_STEPS=N in the environment, the first job of this process
/// to bring the steps this process has run to N or more, at the end of a slice, writes its
/// checkpoint, creates the file named by JAMCAMPAIGN_TEST_FREEZE_MARKER (holding the process id)
/// and stops the process (SIGSTOP) inside the job, once. A test then signals, kills or continues
/// it, knowing that the job is under way and has a checkpoint. Without the variable: nothing.

#include <cstdint>

namespace jam::campaign {

/// Counts a slice of steps run by this process; true once, when the hook is set and the count
/// reaches its N.
bool test_freeze_due(std::int64_t slice_steps);

/// Creates the marker file and stops this process until it is continued (SIGCONT).
void freeze_for_test();

}  // namespace jam::campaign
