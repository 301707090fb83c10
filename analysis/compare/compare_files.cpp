#include "compare/compare_files.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "export/atomic_text_file.hpp"
#include "report/output_manifest.hpp"

namespace jam::analysis {

namespace {

using nlohmann::json;

json number(double x) {
  return std::isfinite(x) ? json(x) : json(nullptr);
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) {
    return text;
  }
  std::string out = "\"";
  for (const char c : text) {
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return out + "\"";
}

std::string csv_number(double x) {
  if (!std::isfinite(x)) {
    return "";
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::string shown(double x, const char* format = "%.4g") {
  if (!std::isfinite(x)) {
    return "—";
  }
  char text[32];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

// A table cell: the reference's value ± its error, a candidate's error ± its error; bold when
// significant, "(P)" on the Pareto front.
std::string cell(const ComparedStore& store, const ComparedAnswer& c) {
  if (!std::isfinite(c.answer.value)) {
    return "—";
  }
  std::string text =
      store.reference
          ? shown(c.answer.value) + (std::isfinite(c.answer.stat_error)
                                         ? " ± " + shown(c.answer.stat_error, "%.2g")
                                         : "")
          : shown(c.error, "%+.3g") +
                (std::isfinite(c.error_stat) ? " ± " + shown(c.error_stat, "%.2g") : "");
  if (c.significant.value_or(false)) {
    text = "**" + text + "**";
  }
  if (c.pairs > 0) {
    text += " (n = " + std::to_string(c.pairs) + ")";
  }
  return c.pareto ? text + " (P)" : text;
}

std::string markdown(const Comparison& comparison, const std::optional<std::string>& figure) {
  const ComparedStore& reference = comparison.stores.front();
  std::ostringstream md;
  const std::size_t candidates = comparison.stores.size() - 1;
  md << "# Accuracy against cost: " << candidates
     << (candidates == 1 ? " candidate" : " candidates") << " against " << reference.campaign
     << "\n\n";
  md << "Reference: `" << reference.campaign << "` (store `" << reference.path << "`, "
     << reference.done << " of " << reference.jobs << " jobs done). The reference column gives "
     << "its answers ± their statistical error; a candidate's column its error, candidate − "
     << "reference, ± the combined statistical error √(σ_ref² + σ²) (paired answers: the "
     << "paired standard error sd/√n over n jobs of the same set and index). **Bold**: "
     << "significant, |error| > 2 × its error. (P): on the answer's Pareto front of |error| "
     << "against core-seconds (the reference counts with error 0).\n\n|  |";
  for (const auto& s : comparison.stores) {
    md << " " << s.label << (s.reference ? " (reference)" : "") << " |";
  }
  md << "\n|---|";
  for (std::size_t s = 0; s < comparison.stores.size(); ++s) {
    md << "---|";
  }
  const auto cost_row = [&](const char* name, auto of) {
    md << "\n| " << name << " |";
    for (const auto& s : comparison.stores) {
      md << " " << of(s) << " |";
    }
  };
  cost_row("core-seconds", [](const ComparedStore& s) { return shown(s.cost.core_seconds); });
  cost_row("particle-steps", [](const ComparedStore& s) { return shown(s.cost.particle_steps); });
  cost_row("worker-seconds", [](const ComparedStore& s) { return shown(s.cost.worker_seconds); });
  cost_row("jobs done", [](const ComparedStore& s) {
    return std::to_string(s.done) + " of " + std::to_string(s.jobs);
  });
  for (std::size_t k = 0; k < reference.answers.size(); ++k) {
    md << "\n| " << reference.answers[k].answer.name << " |";
    for (const auto& s : comparison.stores) {
      md << " " << cell(s, s.answers[k]) << " |";
    }
  }
  md << "\n\n## Pareto front\n\nPer answer, the stores that no other store beats in both "
        "core-seconds and |error|:\n\n";
  for (std::size_t k = 0; k < reference.answers.size(); ++k) {
    md << "- " << reference.answers[k].answer.name << ":";
    std::string front;
    for (const auto& s : comparison.stores) {
      if (s.answers[k].pareto) {
        front += (front.empty() ? " " : ", ") + s.label + (s.reference ? " (reference)" : "");
      }
    }
    md << (front.empty() ? " none (no value in the reference)" : front) << "\n";
  }
  md << "\n## Notes\n\n";
  for (const auto& note : comparison.notes) {
    md << "- " << note << "\n";
  }
  md << "\n## Answers\n\n";
  for (const auto& c : reference.answers) {
    md << "- `" << c.answer.name << "`: " << answer_definition(c.answer.name) << "\n";
  }
  if (figure) {
    md << "\n![|error| against core-seconds](" << *figure << ")\n";
  }
  md << "\nEvery number in `compare.csv` and `compare.json`.\n";
  return md.str();
}

}  // namespace

json comparison_json(const Comparison& comparison) {
  json out;
  out["reference"] = comparison.stores.front().path;
  out["throughput_particle_steps_per_second"] =
      comparison.throughput ? json(*comparison.throughput) : json(nullptr);
  out["cost_basis"] = comparison.throughput ? "particle_steps / throughput" : "worker_seconds";
  out["cost_sets"] = comparison.cost_sets;
  out["notes"] = comparison.notes;
  json definitions, stores = json::array();
  for (const auto& s : comparison.stores) {
    json answers = json::array();
    for (const auto& c : s.answers) {
      definitions[c.answer.name] = answer_definition(c.answer.name);
      answers.push_back({{"answer", c.answer.name},
                         {"value", number(c.answer.value)},
                         {"stat_error", number(c.answer.stat_error)},
                         {"detail", c.answer.detail},
                         {"reference_value", number(c.reference_value)},
                         {"error", number(c.error)},
                         {"error_stat", number(c.error_stat)},
                         {"significant", c.significant ? json(*c.significant) : json(nullptr)},
                         {"pareto", c.pareto},
                         {"pairs", c.pairs}});
    }
    stores.push_back(
        {{"store", s.path},
         {"campaign", s.campaign},
         {"label", s.label},
         {"reference", s.reference},
         {"jobs",
          {{"total", s.jobs}, {"done", s.done}, {"failed", s.failed}, {"pending", s.pending}}},
         {"cost",
          {{"particle_steps", s.cost.particle_steps},
           {"worker_seconds", s.cost.worker_seconds},
           {"core_seconds", s.cost.core_seconds}}},
         {"answers", answers}});
  }
  out["stores"] = stores;
  out["definitions"] = definitions;
  return out;
}

std::string comparison_csv(const Comparison& comparison) {
  std::ostringstream csv;
  csv << "store,campaign,particle_steps,core_seconds,worker_seconds,answer,value,stat_error,"
         "reference_value,error,error_stat,significant,pareto,pairs\n";
  for (const auto& s : comparison.stores) {
    for (const auto& c : s.answers) {
      csv << csv_field(s.path) << ',' << csv_field(s.campaign) << ','
          << csv_number(s.cost.particle_steps) << ',' << csv_number(s.cost.core_seconds) << ','
          << csv_number(s.cost.worker_seconds) << ',' << c.answer.name << ','
          << csv_number(c.answer.value) << ',' << csv_number(c.answer.stat_error) << ','
          << csv_number(c.reference_value) << ',' << csv_number(c.error) << ','
          << csv_number(c.error_stat) << ','
          << (c.significant ? (*c.significant ? "true" : "false") : "") << ','
          << (c.pareto ? "true" : "false") << ',' << (c.pairs > 0 ? std::to_string(c.pairs) : "")
          << '\n';
    }
  }
  return csv.str();
}

void write_comparison_files(const Comparison& comparison, const std::filesystem::path& folder,
                            const std::optional<std::string>& figure) {
  prepare_output_folder(folder);
  write_text_file_atomically((folder / "compare.csv").string(),
                             [&](std::ostream& out) { out << comparison_csv(comparison); });
  write_text_file_atomically((folder / "compare.json").string(), [&](std::ostream& out) {
    out << comparison_json(comparison).dump(2) << "\n";
  });
  write_text_file_atomically((folder / "compare.md").string(),
                             [&](std::ostream& out) { out << markdown(comparison, figure); });
}

}  // namespace jam::analysis
