#pragma once
/// @file
/// The campaign's answers (report/answers.hpp) with both their errors, for report.json and
/// report.md: the statistical error the analysis gives and the systematic error the campaign
/// file states for its settings (plan/systematic_errors.hpp), with its basis and source.

#include <nlohmann/json.hpp>
#include <string>

#include "report/campaign_analysis.hpp"

namespace jam::analysis {

/// {"systematic_errors_source": text or null, "list": [{"answer", "value", "statistical_error",
/// "systematic_error", "systematic_uncertainty",
/// "systematic_basis", "definition", "detail"}, ...]}; NaN becomes null.
nlohmann::json answers_json(const CampaignAnalysis& analysis);

/// A markdown section: one row per answer, its value, statistical and systematic error (with
/// its basis), and the source of the systematic errors (or that the campaign states none).
std::string answers_markdown(const CampaignAnalysis& analysis);

}  // namespace jam::analysis
