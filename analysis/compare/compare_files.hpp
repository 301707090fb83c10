#pragma once
/// @file
/// A comparison of stores as files: compare.csv (one row per store and answer), compare.json
/// (the same, structured, with each store's cost and the throughput used) and compare.md (answers
/// as rows, stores as columns, the Pareto front of each answer).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "compare/store_comparison.hpp"

namespace jam::analysis {

/// The comparison as JSON; NaN (no value) becomes null, an unknown significance null.
nlohmann::json comparison_json(const Comparison& comparison);

/// The rows of compare.csv: store, campaign, particle_steps, core_seconds, worker_seconds,
/// answer, value, stat_error, reference_value, error, error_stat, significant, pareto, pairs
/// (a header line first; an empty field is no value, or an unknown significance).
std::string comparison_csv(const Comparison& comparison);

/// Writes compare.csv, compare.json and compare.md into folder (prepare_output_folder of
/// report/output_manifest.hpp first),
/// each atomically; figure is the PNG's path relative to folder, when one was made. Throws
/// std::runtime_error naming a file that cannot be written.
void write_comparison_files(const Comparison& comparison, const std::filesystem::path& folder,
                            const std::optional<std::string>& figure);

}  // namespace jam::analysis
