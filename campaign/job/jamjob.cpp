/// @file
/// jamjob: runs one specimen job from its JSON description (for debugging, or one specimen).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/usage.hpp"
#include "io/state_file.hpp"
#include "job/job_json.hpp"
#include "job/starting_specimen.hpp"
#include "plan/content_hash.hpp"
#include "protocol/job_runner.hpp"
#include "protocol/job_state_file.hpp"
#include "run/interrupts.hpp"
#include "run/step_slice.hpp"
#include "run/test_freeze.hpp"
#include "system/results_version.hpp"
#include "version/build_info.hpp"

namespace {

void write_rows(const std::filesystem::path& path, const std::vector<jam::core::Row>& rows) {
  std::ofstream out(path);
  const char* separator = "";
  jam::core::visit_row_columns([&](const jam::core::RowColumn& c, auto) {
    out << separator << c.name;
    separator = ",";
  });
  out << '\n' << std::setprecision(17);
  for (const auto& r : rows) {
    separator = "";
    jam::core::visit_row_columns([&](const jam::core::RowColumn&, auto field) {
      out << separator << field(r);
      separator = ",";
    });
    out << '\n';
  }
}

// The content hash of a file's bytes.
std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return jam::campaign::content_hash(bytes);
}

// The JSON name of a stage, in the order of core::Stage's alternatives.
const char* stage_json_name(const jam::core::Stage& stage) {
  static constexpr const char* names[] = {"insert",    "relax", "set_friction",
                                          "isotropic", "shear", "save"};
  static_assert(std::size(names) == std::variant_size_v<jam::core::Stage>);
  return names[stage.index()];
}

// One progress line: the stage, the steps, and the last recorded φ, p', Z.
void print_progress(const jam::core::Job& job, const jam::core::JobRunner& runner, double seconds) {
  const jam::core::JobResult& result = runner.result();
  const std::size_t stage = std::min(result.outcomes.size(), job.stages.size() - 1);
  char line[256];
  std::snprintf(line, sizeof line, "jamjob: stage %zu of %zu (%s), %lld steps done in %.0f s",
                stage + 1, job.stages.size(), stage_json_name(job.stages[stage]),
                static_cast<long long>(runner.simulation() ? runner.simulation()->step_count() : 0),
                seconds);
  std::cout << line;
  if (!result.rows.empty()) {
    const jam::core::Row& r = result.rows.back();
    std::snprintf(line, sizeof line, "; last row: phi %.4f, p' %.3g, q' %.3g, Z %.2f",
                  r.solid_fraction, r.pressure, r.deviatoric, r.coordination);
    std::cout << line;
  }
  std::cout << std::endl;
}

// What jamjob runs, once everything that can be refused has been.
struct Prepared {
  jam::core::Job job;
  std::optional<jam::core::JobRunner> runner;
  nlohmann::json summary;
  std::string identity;  // the job's: its JSON and the specimen it starts from
};

// Reads and checks the job, its start and its checkpoint; throws for anything refused, before
// anything is written.
Prepared prepare(const std::string& job_path, const std::string& start_path,
                 const std::string& out_dir, const std::string& checkpoint_path) {
  Prepared p;
  jam::core::Job& job = p.job;
  std::optional<jam::core::JobRunner>& runner = p.runner;
  nlohmann::json& summary = p.summary;
  std::string& identity = p.identity;
  std::optional<jam::core::State> start;
  if (out_dir.empty()) {
    throw std::invalid_argument("--out: expected a folder (an empty path names none)");
  }
  if (std::filesystem::exists(out_dir) && !std::filesystem::is_directory(out_dir)) {
    throw std::invalid_argument("--out " + out_dir + ": expected a folder, not a file");
  }
  const nlohmann::json description = jam::campaign::read_job_description(job_path);
  job = jam::campaign::parse_job(description, job_path);
  if (!start_path.empty()) {
    start = jam::campaign::read_starting_specimen(start_path, job);
  }
  const std::string start_identity = start_path.empty() ? "" : file_hash(start_path);
  identity = jam::campaign::job_hash(description, start_identity, jam::core::results_version);
  const std::string first_version_identity =
      jam::campaign::job_hash(description, start_identity, 1);
  runner.emplace(job, start);  // refuses a stage list that cannot run
  if (std::filesystem::exists(checkpoint_path)) {
    jam::core::JobState state;
    try {
      state = jam::core::read_job_state_file(checkpoint_path);
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      if (what.find("damaged state file") == std::string::npos &&
          what.find("truncated state file") == std::string::npos) {
        throw;  // unreadable for another reason (permissions, a newer version): no advice to remove
      }
      // Damaged or cut short: no rerun can resume it.
      throw std::invalid_argument(what +
                                  "; it cannot resume the job: remove it to run the job from its "
                                  "beginning (rm '" +
                                  checkpoint_path + "'), or give another --checkpoint");
    }
    if (state.job_identity == first_version_identity) {
      throw std::invalid_argument(
          checkpoint_path +
          ": the checkpoint of this job by a jamjob of results version 1; this "
          "one gives version " +
          std::to_string(jam::core::results_version) +
          " (core/system/results_version.hpp): finish it with the jamjob that began it, or give "
          "another --checkpoint");
    }
    if (!state.job_identity.empty() && state.job_identity != identity) {
      throw std::invalid_argument(checkpoint_path + ": the checkpoint of another job (job " +
                                  state.job_identity + ", not " + identity + " of " + job_path +
                                  (start_path.empty() ? "" : " from " + start_path) +
                                  "); give another --checkpoint");
    }
    runner.emplace(job, state);
    summary["resumed_from"] = checkpoint_path;
    std::cout << "jamjob: resumed from " << checkpoint_path << std::endl;
  }
  return p;
}

// Writes rows.csv, the saved specimens and summary.json into out_dir, and the summary to stdout.
void write_outputs(const std::string& out_dir, const jam::core::JobRunner& runner,
                   nlohmann::json& summary) {
  std::filesystem::create_directories(out_dir);
  const jam::core::JobResult& result = runner.result();
  summary["steps"] = result.steps;
  for (const auto& o : result.outcomes) {
    summary["stages"].push_back({{"stage", jam::core::stage_name(o.stage)},
                                 {"outcome", jam::core::outcome_name(o.outcome)},
                                 {"steps", o.steps}});
  }
  if (!result.rows.empty()) {
    summary["final"] = {{"solid_fraction", result.rows.back().solid_fraction},
                        {"p", result.rows.back().pressure},
                        {"q", result.rows.back().deviatoric}};
  }
  write_rows(std::filesystem::path(out_dir) / "rows.csv", result.rows);
  for (const auto& specimen : result.specimens) {
    const auto file = std::filesystem::path(out_dir) / (specimen.name + ".jamstate");
    jam::core::write_state_file(file.string(), specimen.state);
    summary["specimens"].push_back(file.string());
  }
  std::ofstream(std::filesystem::path(out_dir) / "summary.json") << summary.dump(2) << "\n";
  std::cout << summary.dump() << std::endl;
}

// The command line's values.
struct Options {
  std::string job_path, start_path, out_dir = "jamjob-out", checkpoint_path;
  std::int64_t checkpoint_every = 1'000'000;
  double status_seconds = 30.0;
};

void describe_options(CLI::App& app, Options& o) {
  app.add_option("job", o.job_path, "job description (JSON)")->required();
  app.add_option("--start", o.start_path,
                 "start from a specimen: a saved state (.jamstate), a packing text file (the "
                 "format of bench/packings/: \"N L\" then N lines \"x y z\" [m]) or a LAMMPS "
                 "data file (atom_style sphere, units si)")
      ->check(CLI::ExistingFile);
  app.add_option("--out", o.out_dir, "output folder (rows.csv, summary.json, NAME.jamstate)")
      ->capture_default_str();
  app.add_option("--checkpoint", o.checkpoint_path,
                 "job-state file: resumed from when it exists, rewritten every --checkpoint-every "
                 "steps and at an interrupt (the same command continues a killed job bit for "
                 "bit); default: OUT/checkpoint.jobstate, written only at an interrupt and "
                 "removed when the job ends");
  app.add_option("--checkpoint-every", o.checkpoint_every, "steps between checkpoints")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--status-seconds", o.status_seconds, "wall time between progress lines [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

constexpr int interrupted = 3;

// Runs the prepared job to its end (status 0, or 1 when it fails: the summary says why) or to
// an interrupt (a checkpoint, then status 3). Prints a line as each stage ends and a progress
// line every status_seconds; checkpoints every checkpoint_every steps unless implicit.
int run_job(const Options& o, bool implicit_checkpoint, Prepared& prepared) {
  jam::core::JobRunner& runner = *prepared.runner;
  nlohmann::json& summary = prepared.summary;
  const auto begin = std::chrono::steady_clock::now();
  const auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  const auto checkpoint = [&] {
    jam::core::JobState state = runner.save();
    state.job_identity = prepared.identity;
    const auto folder = std::filesystem::path(o.checkpoint_path).parent_path();
    if (!folder.empty()) {
      std::filesystem::create_directories(folder);
    }
    jam::core::write_job_state_file(o.checkpoint_path, std::move(state));
  };
  const auto steps = [&] { return runner.simulation() ? runner.simulation()->step_count() : 0; };
  int status = 0;
  try {
    auto last_status = begin;
    std::size_t stages_reported = runner.result().outcomes.size();
    std::int64_t since_checkpoint = 0;
    std::int64_t slice = jam::campaign::kFirstSlice;  // steps between looks at the clock
    bool finished = runner.finished();
    while (!finished) {
      const std::int64_t budget =
          implicit_checkpoint ? slice : std::min(slice, o.checkpoint_every - since_checkpoint);
      const std::int64_t before = steps();
      const auto slice_begin = std::chrono::steady_clock::now();
      finished = runner.run(budget);
      slice = jam::campaign::next_slice(
          std::max<std::int64_t>(1, steps() - before),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - slice_begin).count());
      since_checkpoint += steps() - before;
      for (; stages_reported < runner.result().outcomes.size(); ++stages_reported) {
        const auto& outcome = runner.result().outcomes[stages_reported];
        std::cout << "jamjob: stage " << stages_reported + 1 << " ("
                  << jam::core::stage_name(outcome.stage) << ") "
                  << jam::core::outcome_name(outcome.outcome) << " after " << outcome.steps
                  << " steps" << std::endl;
      }
      jam::campaign::count_steps_for_test(steps() - before);
      if (!finished && !jam::campaign::interrupt_requested() && jam::campaign::test_freeze_due()) {
        checkpoint();
        jam::campaign::freeze_for_test();  // a signal sent while stopped is handled below
      }
      if (!finished && jam::campaign::interrupt_requested()) {
        checkpoint();
        std::cerr << "jamjob: interrupted; checkpoint in " << o.checkpoint_path
                  << ": run the same command to resume" << std::endl;
        return interrupted;
      }
      if (!implicit_checkpoint && (finished || since_checkpoint >= o.checkpoint_every)) {
        checkpoint();
        since_checkpoint = 0;
      }
      if (!finished && seconds_since(last_status) >= o.status_seconds) {
        print_progress(prepared.job, runner, seconds_since(begin));
        last_status = std::chrono::steady_clock::now();
      }
    }
    summary["status"] = "done";
  } catch (const std::exception& e) {
    summary["status"] = "failed";
    summary["reason"] = e.what();
    std::cerr << "jamjob: " << e.what() << "\n";
    status = 1;
  }
  if (implicit_checkpoint) {
    std::filesystem::remove(o.checkpoint_path);
  }
  summary["wall_seconds"] = seconds_since(begin);
  return status;
}

}  // namespace

// What each exit status means (--help shows it).
constexpr const char* exit_statuses =
    "0 done; 1 the job failed (a blow-up, a cell too small, a non-finite number: "
    "the reason in summary.json); 2 bad input (nothing written); 3 interrupted by SIGINT, "
    "SIGTERM, SIGHUP or SIGUSR1 after a checkpoint (run the same command to resume); a "
    "command-line "
    "error: 2.";

int main(int argc, char** argv) {
  jam::campaign::catch_interrupts();
  CLI::App app{"jamjob: run one specimen job (JSON) and write its rows, specimens and summary"};
  jam::cli::describe_program(app, jam::core::version_text("jamjob"), exit_statuses);
  Options options;
  describe_options(app, options);
  if (const auto status = jam::cli::parse_command_line(app, argc, argv)) {
    return *status;
  }
  const bool implicit_checkpoint = options.checkpoint_path.empty();
  if (implicit_checkpoint) {
    options.checkpoint_path =
        (std::filesystem::path(options.out_dir) / "checkpoint.jobstate").string();
  }
  Prepared prepared;
  try {
    prepared =
        prepare(options.job_path, options.start_path, options.out_dir, options.checkpoint_path);
  } catch (const std::exception& e) {
    std::cerr << "jamjob: " << e.what() << "\n";
    return 2;  // nothing written
  }
  prepared.summary["job"] = options.job_path;
  const int status = run_job(options, implicit_checkpoint, prepared);
  if (status != interrupted) {
    write_outputs(options.out_dir, *prepared.runner, prepared.summary);
  }
  return status;
}
