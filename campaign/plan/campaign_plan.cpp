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
#include "job/json_fields.hpp"
#include "job/json_file.hpp"
#include "plan/content_hash.hpp"
#include "plan/cost_estimate.hpp"
#include "plan/systematic_errors.hpp"
#include "system/results_version.hpp"

namespace jam::campaign {

namespace {

using nlohmann::json;

/// Bytes one grain needs while its job runs (particles, forces, cell and neighbour lists,
/// springs; measured peak resident size per grain is below 1 kB), with a margin.
constexpr double bytes_per_grain = 2048.0;

/// More jobs than this in one set is a typing error, not a campaign.
constexpr std::int64_t max_jobs_per_set = 1'000'000;

const std::set<std::string> job_fields = {"material", "time_step", "neighbor", "recording"};

// How one parameter takes its value for job k of a set of n jobs.
struct Parameter {
  std::string name;
  std::string kind;  // fixed, list, linear, log, uniform, log_uniform
  json value;        // fixed value, list, or [low, high]
};

Parameter parse_parameter(const JsonFields& check, const std::string& name, const json& spec,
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
  const std::string at = JsonFields::join(path, kind);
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
  const std::optional<std::string> near =
      nearest_key(kind, {"list", "linear", "log", "uniform", "log_uniform"});
  check.fail(at, "one of list, linear, log, uniform, log_uniform" +
                     (near ? " (did you mean \"" + *near + "\"?)" : std::string()));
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
json substitute(const JsonFields& check, const json& node, const json& values,
                const std::string& path, std::set<std::string>& used) {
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
      out[key] = substitute(check, value, values, JsonFields::join(path, key), used);
    }
    return out;
  }
  return node;
}

// True when some string in node is a "$name" placeholder.
bool has_placeholder(const json& node) {
  if (node.is_string()) {
    const auto& s = node.get_ref<const std::string&>();
    return !s.empty() && s.front() == '$';
  }
  if (!node.is_structured()) {
    return false;
  }
  return std::any_of(node.begin(), node.end(), [](const json& n) { return has_placeholder(n); });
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
  std::optional<JobRole> role;  ///< as stated
  /// "part": the set is jobs first .. first + count − 1 of a set of `whole` jobs (the same jobs,
  /// draws and hashes), so that one set can be split into campaigns that each fit a session.
  std::size_t first = 0;
  std::optional<std::size_t> whole;
};

void parse_from(JsonFields& f, SetSpec& s) {
  JsonFields from = f.object("from");
  s.from_path = from.path();
  s.from_set = from.name("set");
  s.from_specimen = from.name("specimen");
  if (from.has("count")) {
    s.from_count = from.required_integer("count", 1, max_jobs_per_set);
  }
  from.finish();
  if (s.count) {
    f.fail(f.at("count"),
           "no count beside \"from\" (the set has from.count jobs, or one per specimen)");
  }
}

SetSpec parse_set(const json& entry, const std::string& path, const std::string& source) {
  JsonFields f(entry, path, source);
  SetSpec s;
  s.path = path;
  s.name = f.name("name");
  s.description = f.free_text("description");
  if (f.has("role")) {
    s.role = role_named(f.free_text("role"));
    if (!s.role) {
      f.fail(f.at("role"), "one of " + role_names());
    }
  }
  for (const auto& key : job_fields) {
    if (const json* value = f.optional(key)) {
      s.overrides[key] = *value;
    }
  }
  const json* stages = f.optional("stages");
  if (!stages || !stages->is_array() || stages->empty()) {
    f.fail(f.at("stages"), "a non-empty array of stages");
  }
  s.stages = *stages;
  if (f.has("count")) {
    s.count = f.required_integer("count", 1, max_jobs_per_set);
  }
  if (const json* parameters = f.optional("parameters")) {
    if (!parameters->is_object()) {
      f.fail(f.at("parameters"), "an object of named parameters");
    }
    for (const auto& [name, spec] : parameters->items()) {
      s.parameters.push_back(parse_parameter(f, name, spec, f.at("parameters." + name)));
    }
  }
  if (f.has("from")) {
    parse_from(f, s);
  }
  if (f.has("part")) {
    JsonFields part = f.object("part");
    s.whole = static_cast<std::size_t>(part.required_integer("of", 1, max_jobs_per_set));
    s.first = static_cast<std::size_t>(
        part.required_integer("first", 0, static_cast<std::int64_t>(*s.whole) - 1));
    part.finish();
    if (!s.from_set.empty()) {
      f.fail(f.at("part"), "no part beside \"from\" (a part of a set that inserts its specimens)");
    }
    if (!s.count) {
      f.fail(f.at("count"), "the number of jobs of this part (with \"part\")");
    }
    if (s.first + static_cast<std::size_t>(*s.count) > *s.whole) {
      f.fail(f.at("count"), "at most " + std::to_string(*s.whole - s.first) +
                                " jobs (part.first + count <= part.of)");
    }
  }
  f.finish();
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

// The campaign file parsed: the defaults (checked at their own path) and the sets.
struct CampaignSpec {
  json defaults = json::object();
  std::vector<SetSpec> sets;
  std::map<std::string, std::size_t> set_by_name;
};

CampaignSpec parse_campaign(const json& campaign, const std::string& source, CampaignPlan& plan) {
  JsonFields top(campaign, "", source);
  top.free_text("$schema");  // the JSON Schema an editor checks the file against
  plan.name = top.name("name");
  plan.description = top.free_text("description");
  if (const json* seed = top.optional("seed")) {
    if (!seed->is_number_integer() || seed->get<std::int64_t>() < 0) {
      top.fail("seed", "a non-negative integer");
    }
    plan.seed = seed->get<std::uint64_t>();
  }
  CampaignSpec spec;
  SpecErrors spec_errors;  // the defaults' and every set's first error at once
  if (const json* defaults = top.optional("defaults")) {
    spec.defaults = *defaults;
    if (!has_placeholder(spec.defaults)) {  // with placeholders: checked in each job
      spec_errors.attempt([&] { check_job_settings(spec.defaults, "defaults", source); });
    }
  }
  if (const json* errors = top.optional("systematic_errors")) {
    try {
      read_systematic_errors(*errors, source);
    } catch (const std::invalid_argument& e) {
      throw CampaignSpecError(e.what());
    }
  }
  const json* sets = top.optional("sets");
  if (!sets || !sets->is_array() || sets->empty()) {
    spec_errors.attempt([&] { top.fail("sets", "a non-empty array of job sets"); });
    spec_errors.attempt([&] { top.finish(); });
    spec_errors.throw_if_any();
  }
  spec_errors.attempt([&] { top.finish(); });
  for (std::size_t k = 0; k < sets->size(); ++k) {
    spec_errors.attempt([&] {
      SetSpec set = parse_set((*sets)[k], "sets[" + std::to_string(k) + "]", source);
      if (!spec.set_by_name.emplace(set.name, spec.sets.size()).second) {
        top.fail(JsonFields::join(set.path, "name"),
                 "a unique set name (\"" + set.name + "\" is used twice)");
      }
      spec.sets.push_back(std::move(set));
    });
  }
  spec_errors.throw_if_any();
  return spec;
}

// Sets in dependency order; a reference to a missing set or a cycle is an error.
std::vector<std::size_t> dependency_order(const CampaignSpec& spec, const JsonFields& check) {
  const auto& sets = spec.sets;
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
      const auto it = spec.set_by_name.find(sets[k].from_set);
      if (it == spec.set_by_name.end()) {
        check.fail(JsonFields::join(sets[k].from_path, "set"),
                   "the name of a set in this campaign (no set \"" + sets[k].from_set + "\")");
      }
      if (!saved_specimens(sets[it->second].stages).contains(sets[k].from_specimen)) {
        check.fail(JsonFields::join(sets[k].from_path, "specimen"),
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
  return order;
}

// The length of a set's listed parameters (all lists of a set are equally long), if any.
std::optional<std::size_t> listed_length(const SetSpec& s, const JsonFields& check) {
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
  return listed;
}

// The n jobs of a source set of source_count that a from-set starts from, chosen reproducibly.
std::vector<std::size_t> chosen_sources(const SetSpec& s, std::size_t source_count, std::size_t n,
                                        std::uint64_t seed) {
  std::vector<std::size_t> pool(source_count);
  std::iota(pool.begin(), pool.end(), 0);
  std::vector<double> key(source_count);
  for (std::size_t j = 0; j < source_count; ++j) {
    key[j] = seeded_draw(seed, s.name, "from", j);
  }
  std::stable_sort(pool.begin(), pool.end(),
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  pool.resize(n);
  std::sort(pool.begin(), pool.end());
  return pool;
}

// Job counts (a set starting from another takes its count from it) and the jobs each from-set
// starts from.
struct SetCounts {
  std::vector<std::size_t> counts;
  std::vector<std::vector<std::size_t>> chosen;
};

SetCounts count_jobs(const CampaignSpec& spec, const std::vector<std::size_t>& order,
                     std::uint64_t seed, const JsonFields& check) {
  SetCounts c{std::vector<std::size_t>(spec.sets.size(), 0),
              std::vector<std::vector<std::size_t>>(spec.sets.size())};
  for (const std::size_t k : order) {
    const SetSpec& s = spec.sets[k];
    const std::optional<std::size_t> listed = listed_length(s, check);
    if (!s.from_set.empty()) {
      const std::size_t source_count = c.counts[spec.set_by_name.at(s.from_set)];
      const std::size_t n = s.from_count ? static_cast<std::size_t>(*s.from_count) : source_count;
      if (n > source_count) {
        check.fail(s.from_path + ".count", "at most the " + std::to_string(source_count) +
                                               " jobs of set \"" + s.from_set + "\"");
      }
      c.chosen[k] = chosen_sources(s, source_count, n, seed);
      c.counts[k] = n;
    } else if (s.count) {
      c.counts[k] = static_cast<std::size_t>(*s.count);
    } else if (listed) {
      c.counts[k] = *listed;
    } else {
      check.fail(JsonFields::join(s.path, "count"), "the number of jobs (or a listed parameter)");
    }
    const std::size_t whole = s.whole.value_or(c.counts[k]);
    if (listed && *listed != whole) {
      check.fail(s.path + ".parameters", "lists of the set's job count (" + std::to_string(whole) +
                                             (s.whole ? ", the whole set's: part.of" : "") + ")");
    }
  }
  return c;
}

// Everything the jobs of a plan are built from.
struct Building {
  const CampaignSpec& spec;
  const SetCounts& counts;
  const JsonFields& check;
  std::vector<std::size_t> first;  // campaign-wide index of each set's first job
  std::vector<double> final_phi;   // estimated φ at each job's end
  std::map<std::string, std::size_t> job_by_hash;
  double memory = 0.0;  // [bytes]
  bool check_memory = true;
};

// Numbers the sets' first jobs; refuses a plan whose jobs would not fit in half the memory.
void number_jobs(Building& b, CampaignPlan& plan) {
  std::size_t total = 0;
  double plan_bytes = 0.0;
  b.first.assign(b.spec.sets.size(), 0);
  for (std::size_t k = 0; k < b.spec.sets.size(); ++k) {
    b.first[k] = total;
    total += b.counts.counts[k];
    plan_bytes += static_cast<double>(b.counts.counts[k]) *
                  planned_job_bytes(b.spec.sets[k], b.spec.defaults);
  }
  if (b.check_memory && plan_bytes > 0.5 * b.memory) {
    b.check.fail("sets", "a plan that fits in memory (" + std::to_string(total) +
                             " jobs need about " + std::to_string(plan_bytes / 1e9) +
                             " GB to plan; this machine has " + std::to_string(b.memory / 1e9) +
                             " GB, and half of it is the limit)");
  }
  plan.jobs.resize(total);
  plan.sets.resize(b.spec.sets.size());
  b.final_phi.assign(total, 0.0);
}

// The job's description with the set's parameters substituted, and the job parsed from it.
void describe_job(const Building& b, const CampaignPlan& plan, const SetSpec& s, std::size_t k,
                  PlannedJob& job, std::set<std::string>& used) {
  const std::size_t j = job.set_index;  // in the whole set, for a part
  json values = json::object();
  values["index"] = j;
  values["seed"] =
      static_cast<std::int64_t>(std::ldexp(seeded_draw(plan.seed, s.name, "$seed", j), 31));
  job.parameters = json::object();
  for (const auto& p : s.parameters) {
    values[p.name] = parameter_value(p, plan.seed, s.name, j, s.whole.value_or(b.counts.counts[k]));
    job.parameters[p.name] = values[p.name];
  }
  json description = b.spec.defaults;
  description.merge_patch(s.overrides);
  description["stages"] = s.stages;
  description = substitute(b.check, description, values, s.path, used);
  const std::string where =
      b.check.source() + ": " + s.path + " (set " + s.name + ", job " + std::to_string(j) + ")";
  job.job = parse_job(description, where);
  const auto step = description.find("time_step");
  if (step == description.end() || !step->contains("safety_factor")) {
    // Where the file names no step, the default of the engine the plan is of.
    job.job.options.safety_factor = core::default_safety_factor(plan.results_version);
  }
  job.description = description;
}

// Where the job's specimen comes from: inserted (grains from the insert stage) or another
// set's saved specimen. Sets start_phi, the estimated φ it starts at; returns the start's
// identity for the job's hash.
json place_start(const Building& b, const CampaignPlan& plan, const SetSpec& s, std::size_t k,
                 PlannedJob& job, double& start_phi) {
  const bool inserts = std::holds_alternative<core::InsertStage>(job.job.stages.front());
  start_phi = 0.0;
  if (!s.from_set.empty()) {
    if (inserts) {
      b.check.fail(s.path + ".stages[0]",
                   "a first stage other than insert (the set starts from set \"" + s.from_set +
                       "\"'s specimens)");
    }
    const std::size_t source_job =
        b.first[b.spec.set_by_name.at(s.from_set)] + b.counts.chosen[k][job.set_index];
    job.source = SpecimenSource{source_job, s.from_specimen};
    job.grains = plan.jobs[source_job].grains;
    start_phi = b.final_phi[source_job];
    return {{"job", plan.jobs[source_job].hash}, {"specimen", s.from_specimen}};
  }
  if (!inserts) {
    b.check.fail(s.path + ".stages[0]",
                 "an insert stage first (or \"from\": a set whose specimens to start from)");
  }
  job.grains =
      inserted_grains(std::get<core::InsertStage>(job.job.stages.front()), job.job.material);
  if (job.grains < 2) {
    b.check.fail(s.path + ".stages[0].insert",
                 "at least 2 grains (solid_fraction·side³ is less than two grain volumes)");
  }
  return nullptr;
}

// Refuses a specimen too large for this machine or a recording beyond recording.max_rows.
void check_job_size(const Building& b, const SetSpec& s, const PlannedJob& job, double start_phi) {
  if (b.check_memory && static_cast<double>(job.grains) * bytes_per_grain > b.memory) {
    b.check.fail(s.path + ".stages[0].insert",
                 "a specimen that fits in memory (" + std::to_string(job.grains) +
                     " grains need about " +
                     std::to_string(static_cast<double>(job.grains) * bytes_per_grain / 1e9) +
                     " GB; this machine has " + std::to_string(b.memory / 1e9) + " GB)");
  }
  const double rows = estimated_rows(job.job, start_phi);
  if (rows > static_cast<double>(job.job.recording.max_rows)) {
    b.check.fail(s.path + ".recording", "a recording of at most recording.max_rows = " +
                                            std::to_string(job.job.recording.max_rows) +
                                            " rows per job (job " + std::to_string(job.set_index) +
                                            " would record about " + std::to_string(rows) +
                                            "; a larger strain_interval or time_interval)");
  }
}

// The set's role: as stated, or derived from its first job; refused when its stages lack what
// the role's analysis reads.
JobRole set_role(const Building& b, const SetSpec& s, const core::Job& first_job) {
  const JobRole role = s.role ? *s.role : derived_role(first_job);
  const std::string missing = role_mismatch(role, first_job);
  if (!missing.empty()) {
    b.check.fail(JsonFields::join(s.path, "role"),
                 std::string("stages a ") + role_name(role) + " has: " + missing);
  }
  return role;
}

void build_job(Building& b, CampaignPlan& plan, const SetSpec& s, std::size_t k, std::size_t j,
               std::set<std::string>& used) {
  PlannedJob& job = plan.jobs[b.first[k] + j];
  job.index = b.first[k] + j;
  job.set = s.name;
  job.set_index = s.first + j;
  plan.sets[k].jobs.push_back(job.index);
  describe_job(b, plan, s, k, job, used);
  if (j == 0) {
    plan.sets[k].role = set_role(b, s, job.job);
  }
  job.role = plan.sets[k].role;
  double start_phi = 0.0;
  const json start = place_start(b, plan, s, k, job, start_phi);
  check_job_size(b, s, job, start_phi);
  job.estimated_steps = estimated_steps(job.job, start_phi);
  b.final_phi[job.index] = estimated_final_solid_fraction(job.job, start_phi);
  job.hash = job_hash(job.description, start, plan.results_version);
  const auto [it, fresh] = b.job_by_hash.emplace(job.hash, job.index);
  if (!fresh) {
    const PlannedJob& twin = plan.jobs[it->second];
    b.check.fail(s.path, "distinct jobs (job " + std::to_string(job.set_index) +
                             " is identical to job " + std::to_string(twin.set_index) + " of set " +
                             twin.set + "; use \"$seed\" or \"$index\" to make them differ)");
  }
}

// Builds the jobs of every set in dependency order (they are numbered in the file's order).
// Each set's first error is kept and the next set built (a set from one in error is skipped:
// its specimens do not exist); all of them are thrown at the end.
void build_jobs(Building& b, CampaignPlan& plan, const std::vector<std::size_t>& order) {
  SpecErrors errors;
  std::set<std::string> in_error;
  for (const std::size_t k : order) {
    const SetSpec& s = b.spec.sets[k];
    if (!s.from_set.empty() && in_error.contains(s.from_set)) {
      in_error.insert(s.name);
      continue;
    }
    const bool built = errors.attempt([&] {
      plan.sets[k].name = s.name;
      plan.sets[k].description = s.description;
      std::set<std::string> used;
      for (std::size_t j = 0; j < b.counts.counts[k]; ++j) {
        build_job(b, plan, s, k, j, used);
      }
      for (const auto& p : s.parameters) {
        if (!used.contains(p.name)) {
          b.check.fail(s.path + ".parameters." + p.name,
                       "a parameter the stages use (\"$" + p.name + "\" appears nowhere)");
        }
      }
    });
    if (!built) {
      in_error.insert(s.name);
    }
  }
  errors.throw_if_any();
}

// The campaign as hashed and stored: the file's JSON without "$schema" (which names the schema
// an editor checks the file against; it is not part of the campaign).
json canonical_campaign(const json& campaign) {
  json canonical = campaign;
  if (canonical.is_object()) {
    canonical.erase("$schema");
  }
  return canonical;
}

}  // namespace

CampaignPlan plan_campaign(const json& campaign, const std::string& source, bool check_memory,
                           int results_version) {
  if (results_version < 1 || results_version > core::results_version) {
    throw CampaignSpecError(
        source + ": a campaign of results version " + std::to_string(results_version) +
        "; this engine plans versions 1 to " + std::to_string(core::results_version) +
        (results_version < 1 ? " (no jamcampaign gives that version: the store's results_version "
                               "attribute is damaged)"
                             : " (a newer jamcampaign made it: read it with that one)"));
  }
  CampaignPlan plan;
  plan.source_file = source;
  plan.results_version = results_version;
  plan.canonical = canonical_campaign(campaign).dump();
  // The identity is the file's and the engine's: the same file run by an engine whose numbers
  // differ (core/system/results_version.hpp) is another campaign.
  plan.hash = campaign_hash(plan.canonical, results_version);
  const CampaignSpec spec = parse_campaign(campaign, source, plan);
  static const json whole = json::object();
  const JsonFields check(whole, "", source);  // for errors about the campaign as a whole
  const std::vector<std::size_t> order = dependency_order(spec, check);
  const SetCounts counts = count_jobs(spec, order, plan.seed, check);
  Building building{.spec = spec,
                    .counts = counts,
                    .check = check,
                    .first = {},
                    .final_phi = {},
                    .job_by_hash = {},
                    .memory = physical_memory_bytes(),
                    .check_memory = check_memory};
  number_jobs(building, plan);
  build_jobs(building, plan, order);
  return plan;
}

std::string campaign_hash(const std::string& canonical, int results_version) {
  // Version 1 hashed the file only.
  return content_hash(
      results_version < 2
          ? canonical
          : json{{"campaign", canonical}, {"results_version", results_version}}.dump());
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
