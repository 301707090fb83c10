#include "compare/store_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "compare/paired_differences.hpp"
#include "compare/pareto_front.hpp"

namespace jam::analysis {

namespace {

// Adds one cost to a sum and recomputes its core-seconds.
void add_cost(StoreCost& sum, const StoreCost& one, std::optional<double> throughput) {
  sum.particle_steps += one.particle_steps;
  sum.worker_seconds += one.worker_seconds;
  sum.core_seconds = throughput ? sum.particle_steps / *throughput : sum.worker_seconds;
}

// The sets every store has.
std::vector<std::string> common_sets(const std::vector<AnalysedStore>& stores) {
  std::vector<std::string> common;
  for (const auto& [set, cost] : stores.front().cost_by_set) {
    bool everywhere = true;
    for (const auto& s : stores) {
      everywhere = everywhere && s.cost_by_set.contains(set);
    }
    if (everywhere) {
      common.push_back(set);
    }
  }
  return common;
}

// The paired answers of a candidate, as answers whose reference value is 0.
std::vector<ComparedAnswer> paired_answers(const CampaignAnalysis& reference,
                                           const CampaignAnalysis& candidate) {
  const PairedDifferences d = paired_differences(reference, candidate);
  std::vector<ComparedAnswer> out;
  for (const auto& [name, difference] :
       {std::pair{"paired_phi_j", d.phi_j}, std::pair{"paired_q_over_p", d.q_over_p},
        std::pair{"paired_ln_p", d.ln_p}}) {
    ComparedAnswer c;
    c.answer.name = name;
    c.answer.value = difference.mean;
    c.answer.stat_error = difference.standard_error;
    c.answer.detail = std::to_string(difference.pairs) + " pairs";
    c.reference_value = 0.0;
    c.error = difference.mean;
    c.error_stat = difference.standard_error;
    c.pairs = difference.pairs;
    out.push_back(c);
  }
  return out;
}

std::vector<ComparedAnswer> compared_answers(const AnalysedStore& reference,
                                             const AnalysedStore& store, bool is_reference) {
  const std::vector<Answer> mine = campaign_answers(store.analysis);
  const std::vector<Answer> theirs = campaign_answers(reference.analysis);
  std::vector<ComparedAnswer> out;
  for (std::size_t k = 0; k < mine.size(); ++k) {
    ComparedAnswer c;
    c.answer = mine[k];
    c.reference_value = theirs[k].value;
    c.error = mine[k].value - theirs[k].value;
    c.error_stat = std::hypot(mine[k].stat_error, theirs[k].stat_error);
    if (mine[k].job != theirs[k].job && !mine[k].job.empty() && !theirs[k].job.empty()) {
      // Another test than the reference's: not comparable.
      c.error = c.error_stat = std::numeric_limits<double>::quiet_NaN();
    }
    out.push_back(c);
  }
  for (auto& c : paired_answers(reference.analysis, store.analysis)) {
    out.push_back(c);
  }
  for (auto& c : out) {
    if (is_reference && std::isfinite(c.error)) {
      c.error = 0.0;  // the reference is its own answer, exactly
      c.error_stat = 0.0;
    }
    if (std::isfinite(c.error) && std::isfinite(c.error_stat)) {
      c.significant = std::abs(c.error) > 2.0 * c.error_stat;
    }
  }
  return out;
}

std::string label_of(const std::string& campaign, const std::string& reference) {
  const std::string prefix = reference + "-";
  return campaign.starts_with(prefix) && campaign.size() > prefix.size()
             ? campaign.substr(prefix.size())
             : campaign;
}

void mark_pareto_fronts(Comparison& comparison) {
  for (std::size_t k = 0; k < comparison.stores.front().answers.size(); ++k) {
    std::vector<CostAndError> points;
    for (const auto& s : comparison.stores) {
      points.push_back({s.cost.core_seconds, std::abs(s.answers[k].error)});
    }
    const std::vector<bool> front = pareto_front(points);
    for (std::size_t s = 0; s < comparison.stores.size(); ++s) {
      comparison.stores[s].answers[k].pareto = front[s];
    }
  }
}

void add_notes(Comparison& c, const std::vector<AnalysedStore>& stores) {
  if (c.throughput) {
    char text[128];
    std::snprintf(text, sizeof text,
                  "cost: core-seconds = particle-steps / %.4g particle-steps per second "
                  "(--throughput)",
                  *c.throughput);
    c.notes.push_back(text);
  } else {
    c.notes.push_back(
        "cost: no --throughput given, core-seconds are the summed wall seconds of the done "
        "jobs (worker-seconds)");
  }
  const auto& reference = stores.front().analysis;
  for (const auto& s : stores) {
    if (s.cost_by_set.size() > c.cost_sets.size()) {
      std::string common, others;
      for (const auto& set : c.cost_sets) {
        common += (common.empty() ? "" : ", ") + set;
      }
      for (const auto& [set, cost] : s.cost_by_set) {
        if (!std::ranges::binary_search(c.cost_sets, set)) {
          others += (others.empty() ? "" : ", ") + set;
        }
      }
      c.notes.push_back("cost: counted over the sets every store has (" +
                        (common.empty() ? std::string("none") : common) + "); " +
                        s.analysis.store_path + " also has " + others + ", whose cost is left out");
    }
  }
  for (std::size_t s = 0; s < stores.size(); ++s) {
    const auto& a = stores[s].analysis;
    if (a.pending > 0 || a.failed > 0) {
      c.notes.push_back(a.store_path + ": " + std::to_string(a.done) + " of " +
                        std::to_string(a.jobs) + " jobs done (" + std::to_string(a.failed) +
                        " failed): its cost and answers cover the done jobs only");
    }
    if (s > 0 && stores[s].seed != stores.front().seed) {
      c.notes.push_back(a.store_path + ": seed " + std::to_string(stores[s].seed) +
                        " differs from the reference's " + std::to_string(stores.front().seed) +
                        ": the paired answers pair different specimens");
    }
    const auto& answers = c.stores[s].answers;
    for (std::size_t k = 0; k < answers.size(); ++k) {
      const std::string& job = answers[k].answer.job;
      const std::string& reference_job = c.stores.front().answers[k].answer.job;
      if (job != reference_job && !job.empty() && !reference_job.empty()) {
        c.notes.push_back(a.store_path + ": " + answers[k].answer.name + " is read from " + job +
                          ", the reference's from " + reference_job + ": no error");
      }
    }
    const bool fewer_sets = stores[s].cost_by_set.size() < stores.front().cost_by_set.size();
    if (s > 0 && a.jobs != reference.jobs && !fewer_sets) {
      c.notes.push_back(a.store_path + ": " + std::to_string(a.jobs) + " jobs, the reference " +
                        std::to_string(reference.jobs) +
                        ": not one campaign with one knob "
                        "changed");
    }
  }
}

}  // namespace

StoreCost store_cost(const std::vector<campaign::StoredJob>& jobs,
                     std::optional<double> throughput) {
  StoreCost cost;
  for (const auto& [set, of_set] : store_cost_by_set(jobs, throughput)) {
    add_cost(cost, of_set, throughput);
  }
  return cost;
}

std::map<std::string, StoreCost> store_cost_by_set(const std::vector<campaign::StoredJob>& jobs,
                                                   std::optional<double> throughput) {
  if (throughput && !(std::isfinite(*throughput) && *throughput > 0.0)) {
    throw std::invalid_argument("--throughput: " + std::to_string(*throughput) +
                                " particle-steps per second is not a positive number");
  }
  std::map<std::string, StoreCost> by_set;
  for (const auto& job : jobs) {
    StoreCost& cost = by_set[job.set];
    if (job.status == campaign::JobStatus::done) {
      StoreCost one;
      one.particle_steps = static_cast<double>(job.grains) * static_cast<double>(job.steps);
      one.worker_seconds = job.wall_seconds;
      add_cost(cost, one, throughput);
    }
  }
  return by_set;
}

AnalysedStore analyse_store(const campaign::StoreReader& store, std::optional<double> throughput) {
  AnalysedStore out{analyse_campaign(store), store_cost_by_set(store.jobs(), throughput), 0};
  const nlohmann::json campaign = store.campaign();
  if (campaign.contains("seed") && campaign["seed"].is_number_unsigned()) {
    out.seed = campaign["seed"].get<std::uint64_t>();
  }
  return out;
}

Comparison compare_stores(const std::vector<AnalysedStore>& stores,
                          std::optional<double> throughput) {
  if (stores.size() < 2) {
    throw std::invalid_argument("--compare: a reference store and at least one candidate needed");
  }
  Comparison c;
  c.throughput = throughput;
  c.cost_sets = common_sets(stores);
  std::set<std::string> labels;
  for (std::size_t s = 0; s < stores.size(); ++s) {
    const CampaignAnalysis& a = stores[s].analysis;
    StoreCost cost;
    for (const auto& set : c.cost_sets) {
      add_cost(cost, stores[s].cost_by_set.at(set), throughput);
    }
    ComparedStore store{a.store_path,
                        a.campaign_name,
                        label_of(a.campaign_name, stores.front().analysis.campaign_name),
                        s == 0,
                        a.jobs,
                        a.done,
                        a.failed,
                        a.pending,
                        cost,
                        compared_answers(stores.front(), stores[s], s == 0)};
    if (!labels.insert(store.label).second) {
      store.label += " (" + std::filesystem::path(a.store_path).stem().string() + ")";
    }
    c.stores.push_back(std::move(store));
  }
  mark_pareto_fronts(c);
  add_notes(c, stores);
  return c;
}

}  // namespace jam::analysis
