#pragma once
/// @file
/// The paper's figures 1–7 (SPEC §4) as PNG, PDF and SVG through gnuplot: data files and one
/// script per figure under folder/figures/ (its variable format, png by default, chooses the
/// terminal), with the paper's reference values drawn where it gives them.

#include <filesystem>
#include <string>
#include <vector>

#include "report/campaign_analysis.hpp"

namespace jam::analysis {

/// Writes the data and scripts and runs gnuplot on each, once per format; returns the paths of
/// the PNGs (relative to folder) of the figures drawn in every format. A figure without data is
/// skipped and named in notes; without gnuplot on PATH, the scripts are written and notes says so.
std::vector<std::string> write_figures(const CampaignAnalysis& analysis,
                                       const std::filesystem::path& folder,
                                       std::vector<std::string>& notes);

}  // namespace jam::analysis
