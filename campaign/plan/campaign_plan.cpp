#include "plan/campaign_plan.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <regex>
#include <set>

#include "job/job_json.hpp"
#include "job/json_file.hpp"
#include "plan/content_hash.hpp"
#include "plan/systematic_errors.hpp"
#include "plan/cost_estimate.hpp"

namespace jam::campaign {

namespace {

using nlohmann::json;

/// Bytes one grain needs while its job runs (particles, forces, cell and neighbour lists,
/// springs; measured peak resident size per grain is below 1 kB), with a margin.
constexpr double bytes_per_grain = 2048.0;

/// More jobs than this in one set is a typing error, not a campaign.
constexpr std::int64_t max_jobs_per_set = 1'000'000;

const std::set<std::string> job_fields = {"material", "time_step", "neighbor", "recording"};

class Checker {
 public:
  explicit Checker(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& expected) const {
    throw CampaignSpecError(source_ + ": " + (path.empty() ? "(top level)" : path) + ": expected " +
                            expected);
  }

  void only_keys(const json& object, const std::string& path,
                 const std::set<std::string>& allowed) const {
    if (!object.is_object()) {
      fail(path, "an object");
    }
    for (const auto& [key, value] : object.items()) {
      if (!allowed.contains(key)) {
        fail(join(path, key), "no such field here (unknown key)");
      }
    }
  }

  std::string name(const json& object, const std::string& key, const std::string& path) const {
    static const std::regex valid("[A-Za-z0-9_][A-Za-z0-9_.-]{0,47}");
    const auto it = object.find(key);
    if (it == object.end() || !it->is_string() ||
        !std::regex_match(it->get<std::string>(), valid)) {
      fail(join(path, key),
           "a name of 1 to 48 letters, digits, '_', '.' or '-', not starting with '.' or '-'");
    }
    return it->get<std::string>();
  }

  std::string text(const json& object, const std::string& key, const std::string& path) const {
    const auto it = object.find(key);
    if (it == object.end()) {
      return "";
    }
    if (!it->is_string()) {
      fail(join(path, key), "a string");
    }
    return it->get<std::string>();
  }

  std::int64_t count(const json& object, const std::string& key, const std::string& path) const {
    const json& v = object.at(key);
    if (!v.is_number_integer() || v.get<std::int64_t>() < 1 ||
        v.get<std::int64_t>() > max_jobs_per_set) {
      fail(join(path, key), "an integer from 1 to " + std::to_string(max_jobs_per_set));
    }
    return v.get<std::int64_t>();
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

// How one parameter takes its value for job k of a set of n jobs.
struct Parameter {
  std::string name;
  std::string kind;  // fixed, list, linear, log, uniform, log_uniform
  json value;        // fixed value, list, or [low, high]
};

Parameter parse_parameter(const Checker& check, const std::string& name, const json& spec,
                          const std::string& path) {
  static const std::regex valid("[A-Za-z_][A-Za-z0-9_]{0,47}");
  if (!std::regex_match(name, valid) || name == "index" || name == "seed") {
    check.fail(path, "a parameter name of letters, digits and '_' (index and seed are built in)");
  }
  if (!spec.is_object()) {
    return {name, "fixed", spec};
  }
  if (spec.size() != 1) {
    check.fail(path,
               "a value, or one of {\"list\": [...]}, {\"linear\": [a, b]}, "
               "{\"log\": [a, b]}, {\"uniform\": [a, b]}, {\"log_uniform\": [a, b]}");
  }
  const std::string kind = spec.begin().key();
  const json& value = spec.begin().value();
  const std::string at = Checker::join(path, kind);
  if (kind == "list") {
    if (!value.is_array() || value.empty()) {
      check.fail(at, "a non-empty array of values");
    }
    return {name, kind, value};
  }
  if (kind == "linear" || kind == "log" || kind == "uniform" || kind == "log_uniform") {
    if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) {
      check.fail(at, "[low, high], two numbers");
    }
    const double low = value[0].get<double>(), high = value[1].get<double>();
    if (!std::isfinite(low) || !std::isfinite(high) || high < low) {
      check.fail(at, "[low, high] with low <= high, both finite");
    }
    if ((kind == "log" || kind == "log_uniform") && low <= 0.0) {
      check.fail(at, "[low, high] with low > 0 (logarithmic)");
    }
    return {name, kind, value};
  }
  check.fail(Checker::join(path, kind), "one of list, linear, log, uniform, log_uniform");
}

json parameter_value(const Parameter& p, std::uint64_t seed, const std::string& set, std::size_t k,
                     std::size_t n) {
  if (p.kind == "fixed") {
    return p.value;
  }
  if (p.kind == "list") {
    return p.value[k];
  }
  const double low = p.value[0].get<double>(), high = p.value[1].get<double>();
  if (p.kind == "linear" || p.kind == "log") {
    const double t = n > 1 ? static_cast<double>(k) / static_cast<double>(n - 1) : 0.0;
    return p.kind == "linear" ? low + (high - low) * t
                              : std::exp(std::log(low) + (std::log(high) - std::log(low)) * t);
  }
  const double u = seeded_draw(seed, set, p.name, k);
  return p.kind == "uniform" ? low + (high - low) * u
                             : std::exp(std::log(low) + (std::log(high) - std::log(low)) * u);
}

// Replaces every string "$name" by the parameter's value; records the names used.
json substitute(const Checker& check, const json& node, const json& values, const std::string& path,
                std::set<std::string>& used) {
  if (node.is_string()) {
    const std::string s = node.get<std::string>();
    if (!s.empty() && s.front() == '$') {
      const std::string name = s.substr(1);
      if (!values.contains(name)) {
        check.fail(path, "a defined parameter (\"" + s + "\" is not one of the set's parameters, " +
                             "$index or $seed)");
      }
      used.insert(name);
      return values.at(name);
    }
    return node;
  }
  if (node.is_array()) {
    json out = json::array();
    for (std::size_t k = 0; k < node.size(); ++k) {
      out.push_back(substitute(check, node[k], values, path + "[" + std::to_string(k) + "]", used));
    }
    return out;
  }
  if (node.is_object()) {
    json out = json::object();
    for (const auto& [key, value] : node.items()) {
      out[key] = substitute(check, value, values, Checker::join(path, key), used);
    }
    return out;
  }
  return node;
}

struct SetSpec {
  std::string name, description, path;
  json overrides = json::object();
  json stages;
  std::vector<Parameter> parameters;
  std::optional<std::int64_t> count;
  std::string from_set, from_specimen;
  std::optional<std::int64_t> from_count;
  std::string from_path;
};

SetSpec parse_set(const Checker& check, const json& entry, const std::string& path) {
  check.only_keys(entry, path,
                  {"name", "description", "count", "parameters", "from", "stages", "material",
                   "time_step", "neighbor", "recording"});
  SetSpec s;
  s.path = path;
  s.name = check.name(entry, "name", path);
  s.description = check.text(entry, "description", path);
  for (const auto& key : job_fields) {
    if (entry.contains(key)) {
      s.overrides[key] = entry.at(key);
    }
  }
  if (!entry.contains("stages") || !entry.at("stages").is_array() || entry.at("stages").empty()) {
    check.fail(Checker::join(path, "stages"), "a non-empty array of stages");
  }
  s.stages = entry.at("stages");
  if (entry.contains("count")) {
    s.count = check.count(entry, "count", path);
  }
  if (entry.contains("parameters")) {
    const json& parameters = entry.at("parameters");
    if (!parameters.is_object()) {
      check.fail(Checker::join(path, "parameters"), "an object of named parameters");
    }
    for (const auto& [name, spec] : parameters.items()) {
      s.parameters.push_back(
          parse_parameter(check, name, spec, Checker::join(path, "parameters." + name)));
    }
  }
  if (entry.contains("from")) {
    s.from_path = Checker::join(path, "from");
    const json& from = entry.at("from");
    check.only_keys(from, s.from_path, {"set", "specimen", "count"});
    s.from_set = check.name(from, "set", s.from_path);
    s.from_specimen = check.name(from, "specimen", s.from_path);
    if (from.contains("count")) {
      s.from_count = check.count(from, "count", s.from_path);
    }
    if (s.count) {
      check.fail(Checker::join(path, "count"),
                 "no count beside \"from\" (the set has from.count jobs, or one per specimen)");
    }
  }
  return s;
}

// Names of the specimens a set's stages save.
std::set<std::string> saved_specimens(const json& stages) {
  std::set<std::string> names;
  for (const auto& stage : stages) {
    if (stage.is_object() && stage.contains("save")) {
      const json& save = stage.at("save");
      names.insert(save.is_object() && save.contains("name") && save.at("name").is_string()
                       ? save.at("name").get<std::string>()
                       : "specimen");
    }
  }
  return names;
}

// Bytes one planned job of a set takes in memory: its JSON description (as a parsed tree,
// about eight times its text), its parsed stages, hash and parameters.
double planned_job_bytes(const SetSpec& s, const json& defaults) {
  return 8.0 * static_cast<double>(s.stages.dump().size() + s.overrides.dump().size() +
                                   defaults.dump().size()) +
         4096.0;
}

double physical_memory_bytes() {
  return static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

}  // namespace

CampaignPlan plan_campaign(const json& campaign, const std::string& source, bool check_memory) {
  const Checker check(source);
  check.only_keys(campaign, "",
                  {"name", "description", "seed", "defaults", "sets", "systematic_errors"});
  if (campaign.contains("systematic_errors")) {
    try {
      read_systematic_errors(campaign.at("systematic_errors"), source);
    } catch (const std::invalid_argument& e) {
      throw CampaignSpecError(e.what());
    }
  }
  CampaignPlan plan;
  plan.source_file = source;
  plan.canonical = campaign.dump();
  plan.hash = content_hash(plan.canonical);
  plan.name = check.name(campaign, "name", "");
  plan.description = check.text(campaign, "description", "");
  if (campaign.contains("seed")) {
    const json& seed = campaign.at("seed");
    if (!seed.is_number_integer() || seed.get<std::int64_t>() < 0) {
      check.fail("seed", "a non-negative integer");
    }
    plan.seed = seed.get<std::uint64_t>();
  }
  json defaults = json::object();
  if (campaign.contains("defaults")) {
    defaults = campaign.at("defaults");
    std::set<std::string> allowed(job_fields.begin(), job_fields.end());
    check.only_keys(defaults, "defaults", allowed);
  }
  if (!campaign.contains("sets") || !campaign.at("sets").is_array() ||
      campaign.at("sets").empty()) {
    check.fail("sets", "a non-empty array of job sets");
  }

  std::vector<SetSpec> sets;
  std::map<std::string, std::size_t> set_by_name;
  for (std::size_t k = 0; k < campaign.at("sets").size(); ++k) {
    sets.push_back(parse_set(check, campaign.at("sets")[k], "sets[" + std::to_string(k) + "]"));
    if (!set_by_name.emplace(sets.back().name, k).second) {
      check.fail(Checker::join(sets.back().path, "name"),
                 "a unique set name (\"" + sets.back().name + "\" is used twice)");
    }
  }

  // Sets in dependency order; a reference to a missing set or a cycle is an error.
  std::vector<std::size_t> order;
  std::vector<int> mark(sets.size(), 0);  // 0 new, 1 visiting, 2 done
  std::function<void(std::size_t)> visit = [&](std::size_t k) {
    if (mark[k] == 2) {
      return;
    }
    if (mark[k] == 1) {
      check.fail(sets[k].from_path, "no cycle of sets starting from each other's specimens");
    }
    mark[k] = 1;
    if (!sets[k].from_set.empty()) {
      const auto it = set_by_name.find(sets[k].from_set);
      if (it == set_by_name.end()) {
        check.fail(Checker::join(sets[k].from_path, "set"),
                   "the name of a set in this campaign (no set \"" + sets[k].from_set + "\")");
      }
      if (!saved_specimens(sets[it->second].stages).contains(sets[k].from_specimen)) {
        check.fail(Checker::join(sets[k].from_path, "specimen"),
                   "a specimen that set \"" + sets[k].from_set +
                       "\" saves (no save stage named \"" + sets[k].from_specimen + "\")");
      }
      visit(it->second);
    }
    mark[k] = 2;
    order.push_back(k);
  };
  for (std::size_t k = 0; k < sets.size(); ++k) {
    visit(k);
  }

  // Job counts (a set starting from another takes its count from it) and the jobs each
  // from-set starts from, chosen reproducibly.
  std::vector<std::size_t> counts(sets.size(), 0);
  std::vector<std::vector<std::size_t>> chosen(sets.size());
  for (const std::size_t k : order) {
    SetSpec& s = sets[k];
    std::optional<std::size_t> listed;
    for (const auto& p : s.parameters) {
      if (p.kind == "list") {
        if (listed && *listed != p.value.size()) {
          check.fail(s.path + ".parameters." + p.name,
                     "a list as long as the set's other lists (" + std::to_string(*listed) + ")");
        }
        listed = p.value.size();
      }
    }
    if (!s.from_set.empty()) {
      const std::size_t source_count = counts[set_by_name.at(s.from_set)];
      const std::size_t n = s.from_count ? static_cast<std::size_t>(*s.from_count) : source_count;
      if (n > source_count) {
        check.fail(s.from_path + ".count", "at most the " + std::to_string(source_count) +
                                               " jobs of set \"" + s.from_set + "\"");
      }
      std::vector<std::size_t> pool(source_count);
      std::iota(pool.begin(), pool.end(), 0);
      std::vector<double> key(source_count);
      for (std::size_t j = 0; j < source_count; ++j) {
        key[j] = seeded_draw(plan.seed, s.name, "from", j);
      }
      std::stable_sort(pool.begin(), pool.end(),
                       [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
      pool.resize(n);
      std::sort(pool.begin(), pool.end());
      chosen[k] = pool;
      counts[k] = n;
    } else if (s.count) {
      counts[k] = static_cast<std::size_t>(*s.count);
    } else if (listed) {
      counts[k] = *listed;
    } else {
      check.fail(Checker::join(s.path, "count"), "the number of jobs (or a listed parameter)");
    }
    if (listed && *listed != counts[k]) {
      check.fail(s.path + ".parameters",
                 "lists of the set's job count (" + std::to_string(counts[k]) + ")");
    }
  }

  // Number the jobs in the file's order, then build them in dependency order.
  std::vector<std::size_t> first(sets.size(), 0);
  std::size_t total = 0;
  double plan_bytes = 0.0;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    first[k] = total;
    total += counts[k];
    plan_bytes += static_cast<double>(counts[k]) * planned_job_bytes(sets[k], defaults);
  }
  const double memory = physical_memory_bytes();
  if (check_memory && plan_bytes > 0.5 * memory) {
    check.fail("sets", "a plan that fits in memory (" + std::to_string(total) +
                           " jobs need about " + std::to_string(plan_bytes / 1e9) +
                           " GB to plan; this machine has " + std::to_string(memory / 1e9) +
                           " GB, and half of it is the limit)");
  }
  plan.jobs.resize(total);
  plan.sets.resize(sets.size());
  std::vector<double> final_phi(total, 0.0);
  std::map<std::string, std::size_t> job_by_hash;
  for (const std::size_t k : order) {
    const SetSpec& s = sets[k];
    plan.sets[k].name = s.name;
    plan.sets[k].description = s.description;
    std::set<std::string> used;
    for (std::size_t j = 0; j < counts[k]; ++j) {
      PlannedJob& job = plan.jobs[first[k] + j];
      job.index = first[k] + j;
      job.set = s.name;
      job.set_index = j;
      plan.sets[k].jobs.push_back(job.index);

      json values = json::object();
      values["index"] = j;
      values["seed"] =
          static_cast<std::int64_t>(std::ldexp(seeded_draw(plan.seed, s.name, "$seed", j), 31));
      job.parameters = json::object();
      for (const auto& p : s.parameters) {
        values[p.name] = parameter_value(p, plan.seed, s.name, j, counts[k]);
        job.parameters[p.name] = values[p.name];
      }
      json description = defaults;
      description.merge_patch(s.overrides);
      description["stages"] = s.stages;
      description = substitute(check, description, values, s.path, used);
      const std::string where =
          source + ": " + s.path + " (set " + s.name + ", job " + std::to_string(j) + ")";
      try {
        job.job = parse_job(description, where);
      } catch (const JobSpecError& e) {
        throw CampaignSpecError(e.what());
      }
      job.description = description;

      const bool inserts = std::holds_alternative<core::InsertStage>(job.job.stages.front());
      double start_phi = 0.0;
      json start = nullptr;
      if (!s.from_set.empty()) {
        if (inserts) {
          check.fail(s.path + ".stages[0]",
                     "a first stage other than insert (the set starts "
                     "from set \"" +
                         s.from_set + "\"'s specimens)");
        }
        const std::size_t source_job = first[set_by_name.at(s.from_set)] + chosen[k][j];
        job.source = SpecimenSource{source_job, s.from_specimen};
        job.grains = plan.jobs[source_job].grains;
        start_phi = final_phi[source_job];
        start = {{"job", plan.jobs[source_job].hash}, {"specimen", s.from_specimen}};
      } else {
        if (!inserts) {
          check.fail(s.path + ".stages[0]",
                     "an insert stage first (or \"from\": a set whose specimens to start from)");
        }
        job.grains =
            inserted_grains(std::get<core::InsertStage>(job.job.stages.front()), job.job.material);
        if (job.grains < 2) {
          check.fail(s.path + ".stages[0].insert",
                     "at least 2 grains (solid_fraction·side³ is "
                     "less than two grain volumes)");
        }
      }
      if (check_memory && static_cast<double>(job.grains) * bytes_per_grain > memory) {
        check.fail(s.path + ".stages[0].insert",
                   "a specimen that fits in memory (" + std::to_string(job.grains) +
                       " grains need about " +
                       std::to_string(static_cast<double>(job.grains) * bytes_per_grain / 1e9) +
                       " GB; this machine has " + std::to_string(memory / 1e9) + " GB)");
      }
      job.estimated_steps = estimated_steps(job.job, start_phi);
      const double rows = estimated_rows(job.job, start_phi);
      if (rows > static_cast<double>(job.job.recording.max_rows)) {
        check.fail(s.path + ".recording", "a recording of at most recording.max_rows = " +
                                              std::to_string(job.job.recording.max_rows) +
                                              " rows per job (job " + std::to_string(j) +
                                              " would record about " + std::to_string(rows) +
                                              "; a larger strain_interval or time_interval)");
      }
      final_phi[job.index] = estimated_final_solid_fraction(job.job, start_phi);
      job.hash = content_hash(json{{"job", description}, {"start", start}}.dump());
      const auto [it, fresh] = job_by_hash.emplace(job.hash, job.index);
      if (!fresh) {
        const PlannedJob& twin = plan.jobs[it->second];
        check.fail(s.path, "distinct jobs (job " + std::to_string(j) + " is identical to job " +
                               std::to_string(twin.set_index) + " of set " + twin.set +
                               "; use \"$seed\" or \"$index\" to make them differ)");
      }
    }
    for (const auto& p : s.parameters) {
      if (!used.contains(p.name)) {
        check.fail(s.path + ".parameters." + p.name,
                   "a parameter the stages use (\"$" + p.name + "\" appears nowhere)");
      }
    }
  }
  return plan;
}

CampaignPlan read_campaign_file(const std::string& path) {
  json campaign;
  try {
    campaign = read_json_file(path);
  } catch (const std::invalid_argument& e) {
    throw CampaignSpecError(e.what());
  }
  return plan_campaign(campaign, path);
}

}  // namespace jam::campaign
