#pragma once
/// @file
/// The version of the numbers the engine gives a job: raised by every change that alters a job's
/// results for the same input (a default, a force law, the integrator, the order of a sum), so
/// that a store or job file made by another version is not resumed with this one.
///
/// - 1: until 2026-12-17, the requested time step 0.2 of the pair's limit.
/// - 2: the requested time step 0.4 of the pair's limit (docs/studies/accuracy-cost.md).

namespace jam::core {

/// This engine's results version (see the file's comment for what each version changed).
inline constexpr int results_version = 2;

/// The default requested time step of a results version, as a fraction of the pair's stable
/// limit: what a stored campaign of that version ran at where its file names no step.
constexpr double default_safety_factor(int version) {
  return version < 2 ? 0.2 : 0.4;
}

}  // namespace jam::core
