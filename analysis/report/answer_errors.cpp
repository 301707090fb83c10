#include "report/answer_errors.hpp"

#include <cmath>
#include <sstream>

#include "report/answers.hpp"

namespace jam::analysis {

namespace {

nlohmann::json number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

// Four significant digits, "—" for no value; with_sign: a + before a positive value.
std::string shown(double x, bool with_sign = false) {
  if (!std::isfinite(x)) {
    return "—";
  }
  std::ostringstream out;
  out.precision(4);
  if (with_sign) {
    out << std::showpos;
  }
  out << x;
  return out.str();
}

}  // namespace

nlohmann::json answers_json(const CampaignAnalysis& a) {
  nlohmann::json list = nlohmann::json::array();
  for (const Answer& answer : campaign_answers(a)) {
    list.push_back({{"answer", answer.name},
                    {"value", number(answer.value)},
                    {"statistical_error", number(answer.stat_error)},
                    {"systematic_error", number(answer.systematic_error)},
                    {"systematic_uncertainty", number(answer.systematic_uncertainty)},
                    {"systematic_basis", answer.systematic_basis},
                    {"definition", answer_definition(answer.name)},
                    {"detail", answer.detail}});
  }
  const std::string& source = a.systematic_errors.source;
  return {{"systematic_errors_source",
           source.empty() ? nlohmann::json(nullptr) : nlohmann::json(source)},
          {"list", list}};
}

std::string answers_markdown(const CampaignAnalysis& a) {
  std::ostringstream md;
  md << "## Answers and their errors\n\n";
  if (a.systematic_errors.source.empty()) {
    md << "The campaign file states no systematic errors (`systematic_errors`, "
          "docs/studies/accuracy-cost.md): only the statistical ones are known.\n\n";
  } else {
    md << "Systematic error: the expected bias of this campaign's settings against the "
          "converged protocol (campaign − converged), from "
       << a.systematic_errors.source << ".\n\n";
  }
  md << "| answer | value | statistical error | systematic error | its basis |\n"
        "|---|---|---|---|---|\n";
  for (const Answer& answer : campaign_answers(a)) {
    md << "| " << answer.name << " | " << shown(answer.value) << " | ± " << shown(answer.stat_error)
       << " | " << shown(answer.systematic_error, true)
       << (std::isfinite(answer.systematic_uncertainty)
               ? " ± " + shown(answer.systematic_uncertainty)
               : std::string())
       << " | " << (answer.systematic_basis.empty() ? "not stated" : answer.systematic_basis)
       << " |\n";
  }
  md << "\n";
  return md.str();
}

}  // namespace jam::analysis
