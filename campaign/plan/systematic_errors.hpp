#pragma once
/// @file
/// The expected bias of a campaign's answers from its shortcuts, as a study measured it: the
/// campaign file's optional "systematic_errors" object, which the analysis reports beside each
/// answer's statistical error.
///
///   "systematic_errors": {
///     "source": "docs/studies/accuracy-cost.md (2026-12-17)",
///     "answers": {
///       "phi_jm": {"value": -0.003, "uncertainty": 0.003,
///                  "basis": "compression at 10/s instead of 1/s: ..."},
///       ...
///     }
///   }
///
/// value is the expected answer of these settings minus that of the converged protocol (the
/// paper's: N = 14 000, loading at 1/s, relaxations to force balance), in the answer's unit;
/// uncertainty (optional, ≥ 0) is one standard error of that estimate; basis says which measured
/// effects it adds up and what is not measured.

#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace jam::campaign {

/// The answers a campaign's analysis gives, by the names of report.json and of
/// jamanalyze --compare (analysis/compare/answers.hpp).
const std::vector<std::string>& answer_names();

/// One answer's expected bias.
struct SystematicError {
  double value = 0.0;  ///< expected bias, the answer's unit (signed: campaign − converged)
  /// One standard error of the bias estimate, the answer's unit; NaN when not stated.
  double uncertainty = std::numeric_limits<double>::quiet_NaN();
  std::string basis;  ///< what it adds up, what is not measured
};

/// A campaign's systematic errors; empty answers when the campaign states none.
struct SystematicErrors {
  std::string source;                              ///< the study they come from
  std::map<std::string, SystematicError> answers;  ///< by answer name
};

/// Reads the "systematic_errors" object (the value of that key). Throws std::invalid_argument
/// naming file and JSON path (file: "systematic_errors.answers.phi_jm.value: expected ...") on
/// an unknown answer, a missing or non-finite value, a negative or non-finite uncertainty, a
/// missing source or basis, or another key.
SystematicErrors read_systematic_errors(const nlohmann::json& object, const std::string& file);

}  // namespace jam::campaign
