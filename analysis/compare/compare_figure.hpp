#pragma once
/// @file
/// The comparison as a figure through gnuplot: one panel per answer, |error| against
/// core-seconds, log–log, the reference drawn at its cost (error 0, at the panel's foot) and the
/// Pareto front as a line, each point labelled with its store's label.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "compare/store_comparison.hpp"

namespace jam::analysis {

/// Writes folder/figures/compare.dat and compare.gp and runs gnuplot on it; returns
/// "figures/compare.png" when the PNG was made. Without gnuplot on PATH, or when it fails, the
/// script and data are written and notes says so. A point of zero or unknown error cannot be drawn
/// on a log axis and is left out. Throws std::runtime_error naming a file that cannot be written.
std::optional<std::string> write_comparison_figure(const Comparison& comparison,
                                                   const std::filesystem::path& folder,
                                                   std::vector<std::string>& notes);

}  // namespace jam::analysis
