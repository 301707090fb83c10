#pragma once
/// @file
/// A reference store and candidate stores of the same campaign with one knob changed
/// (campaigns/studies/make_variants.py), compared answer by answer: each answer's error against
/// the reference with its statistical error, the paired per-job differences, each store's cost,
/// and per answer the Pareto front of |error| against cost.

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "report/answers.hpp"
#include "report/campaign_analysis.hpp"
#include "store/store_reader.hpp"

namespace jam::analysis {

/// What the done jobs of a store cost.
struct StoreCost {
  double particle_steps = 0.0;  ///< Σ over done jobs of grains × steps
  double worker_seconds = 0.0;  ///< Σ over done jobs of the job table's wall seconds [s]
  /// The cost compared [s]: particle_steps / throughput, or worker_seconds without a throughput.
  double core_seconds = 0.0;
};

/// The cost of a store's done jobs; throughput in particle-steps per second of one core. Throws
/// std::invalid_argument when throughput is given and not positive and finite.
StoreCost store_cost(const std::vector<campaign::StoredJob>& jobs,
                     std::optional<double> throughput);

/// The cost of each set's done jobs (every set of the store has an entry, also one with none
/// done); throughput as for store_cost.
std::map<std::string, StoreCost> store_cost_by_set(const std::vector<campaign::StoredJob>& jobs,
                                                   std::optional<double> throughput);

/// One store analysed, ready to be compared.
struct AnalysedStore {
  CampaignAnalysis analysis;
  std::map<std::string, StoreCost> cost_by_set;  ///< by set name
  std::uint64_t seed = 0;                        ///< the campaign's seed
};

/// Reads and analyses a store (analyse_campaign) and sums its cost.
AnalysedStore analyse_store(const campaign::StoreReader& store, std::optional<double> throughput);

/// One answer of one store against the reference's.
struct ComparedAnswer {
  Answer answer;  ///< the store's value and statistical error
  double reference_value = std::numeric_limits<double>::quiet_NaN();  ///< 0 for a paired answer
  /// value − reference_value (a paired answer: the mean paired difference); 0 for the reference;
  /// NaN when the answer is read from another job than the reference's (Answer::job).
  double error = std::numeric_limits<double>::quiet_NaN();
  /// √(σ_reference² + σ²), or the paired standard error; 0 for the reference.
  double error_stat = std::numeric_limits<double>::quiet_NaN();
  std::optional<bool> significant;  ///< |error| > 2·error_stat; none when error_stat is unknown
  bool pareto = false;              ///< on the answer's Pareto front of |error| against cost
  std::size_t pairs = 0;            ///< a paired answer's n; 0 for the others
};

/// One store of the comparison.
struct ComparedStore {
  std::string path, campaign;
  std::string label;  ///< the campaign name's suffix after the reference's ("time_step-0.4")
  bool reference = false;
  std::size_t jobs = 0, done = 0, failed = 0, pending = 0;
  /// The cost of its done jobs in the sets every compared store has (Comparison::cost_sets):
  /// a variant that keeps only some of the base's sets is priced against the same sets of the
  /// reference.
  StoreCost cost;
  std::vector<ComparedAnswer> answers;  ///< campaign_answers, then the three paired answers
};

/// The whole comparison.
struct Comparison {
  std::optional<double> throughput;    ///< particle-steps per second of one core, when given
  std::vector<ComparedStore> stores;   ///< the reference first
  std::vector<std::string> cost_sets;  ///< the sets the costs are counted over, sorted
  std::vector<std::string> notes;      ///< the cost basis and anything that weakens a comparison
};

/// Compares stores[1..] with stores[0], the reference. Throws std::invalid_argument with fewer
/// than two stores.
Comparison compare_stores(const std::vector<AnalysedStore>& stores,
                          std::optional<double> throughput);

}  // namespace jam::analysis
