/// @file
/// jamjob: runs one specimen job from its JSON description (for debugging, or one specimen).

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "io/state_file.hpp"
#include "job/job_json.hpp"
#include "plan/content_hash.hpp"
#include "protocol/job_runner.hpp"
#include "protocol/job_state_file.hpp"

namespace {

// The rows as CSV: a header of the columns' names, then one line per row (17 digits).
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

// What jamjob was asked for.
struct Request {
  std::string job_path, start_path, out_dir = "jamjob-out", checkpoint_path;
  std::int64_t checkpoint_every = 1'000'000;
};

// The job ready to run: everything that can be refused has been.
struct Prepared {
  jam::core::Job job;
  std::optional<jam::core::JobRunner> runner;
  nlohmann::json summary;
  std::string identity;  // the job's: its JSON and the specimen it starts from
};

// Reads and checks the job, its start and its checkpoint into p; throws for anything refused.
void prepare(const Request& r, Prepared& p) {
  if (r.out_dir.empty()) {
    throw std::invalid_argument("--out: expected a folder (an empty path names none)");
  }
  if (std::filesystem::exists(r.out_dir) && !std::filesystem::is_directory(r.out_dir)) {
    throw std::invalid_argument("--out " + r.out_dir + ": expected a folder, not a file");
  }
  const nlohmann::json description = jam::campaign::read_job_description(r.job_path);
  p.job = jam::campaign::parse_job(description, r.job_path);
  std::optional<jam::core::State> start;
  if (!r.start_path.empty()) {
    start = jam::core::read_state_file(r.start_path);
  }
  p.identity = jam::campaign::content_hash(nlohmann::json{
      {"job", description}, {"start", r.start_path.empty() ? "" : file_hash(r.start_path)}}
                                               .dump());
  p.runner.emplace(p.job, start);  // refuses a stage list that cannot run
  if (!r.checkpoint_path.empty() && std::filesystem::exists(r.checkpoint_path)) {
    jam::core::JobState state = jam::core::read_job_state_file(r.checkpoint_path);
    if (!state.job_identity.empty() && state.job_identity != p.identity) {
      throw std::invalid_argument(r.checkpoint_path + ": the checkpoint of another job (job " +
                                  state.job_identity + ", not " + p.identity + " of " + r.job_path +
                                  (r.start_path.empty() ? "" : " from " + r.start_path) +
                                  "); give another --checkpoint");
    }
    p.runner.emplace(p.job, state);
    p.summary["resumed_from"] = r.checkpoint_path;
  }
}

// Runs the job to its end, checkpointing when asked; returns the exit status (1: it failed).
int run(const Request& r, Prepared& p) {
  const auto checkpoint = [&] {
    jam::core::JobState state = p.runner->save();
    state.job_identity = p.identity;
    jam::core::write_job_state_file(r.checkpoint_path, std::move(state));
  };
  try {
    if (r.checkpoint_path.empty()) {
      p.runner->run_to_end();
    } else {
      while (!p.runner->run(r.checkpoint_every)) {
        checkpoint();
      }
      checkpoint();
    }
    p.summary["status"] = "done";
    return 0;
  } catch (const std::exception& e) {
    p.summary["status"] = "failed";
    p.summary["reason"] = e.what();
    std::cerr << "jamjob: " << e.what() << "\n";
    return 1;
  }
}

// Writes rows.csv, the saved specimens and summary.json into the output folder.
void write_outputs(const Request& r, Prepared& p) {
  std::filesystem::create_directories(r.out_dir);
  const jam::core::JobResult& result = p.runner->result();
  nlohmann::json& summary = p.summary;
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
  write_rows(std::filesystem::path(r.out_dir) / "rows.csv", result.rows);
  for (const auto& specimen : result.specimens) {
    const auto file = std::filesystem::path(r.out_dir) / (specimen.name + ".jamstate");
    jam::core::write_state_file(file.string(), specimen.state);
    summary["specimens"].push_back(file.string());
  }
  std::ofstream(std::filesystem::path(r.out_dir) / "summary.json") << summary.dump(2) << "\n";
  std::cout << summary.dump() << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"jamjob: run one specimen job (JSON) and write its rows, specimens and summary"};
  Request request;
  app.add_option("job", request.job_path, "job description (JSON)")->required();
  app.add_option("--start", request.start_path, "start from a saved specimen (.jamstate)")
      ->check(CLI::ExistingFile);
  app.add_option("--out", request.out_dir, "output folder (rows.csv, summary.json, NAME.jamstate)");
  app.add_option("--checkpoint", request.checkpoint_path,
                 "job-state file: resumed from when it exists, rewritten every --checkpoint-every "
                 "steps (the same command continues a killed job bit for bit)");
  app.add_option("--checkpoint-every", request.checkpoint_every, "steps between checkpoints")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  // Everything that can be refused is refused here, before anything is written.
  Prepared prepared;
  try {
    prepare(request, prepared);
  } catch (const std::exception& e) {
    std::cerr << "jamjob: " << e.what() << "\n";
    return 2;  // nothing written
  }
  prepared.summary["job"] = request.job_path;
  const auto begin = std::chrono::steady_clock::now();
  const int status = run(request, prepared);
  prepared.summary["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  write_outputs(request, prepared);
  return status;
}
