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
#include "protocol/job_runner.hpp"
#include "protocol/job_state_file.hpp"

namespace {

void write_rows(const std::filesystem::path& path, const std::vector<jam::core::Row>& rows) {
  std::ofstream out(path);
  out << "step,time,strain_1,strain_2,strain_3,solid_fraction,stress_xx,stress_yy,stress_zz,"
         "stress_xy,stress_xz,stress_yz,p,q,z,z4,rattler_fraction,kinetic_energy,"
         "unbalanced_force_ratio,friction,stage\n";
  out << std::setprecision(17);
  for (const auto& r : rows) {
    out << r.step << ',' << r.time << ',' << r.strain[0] << ',' << r.strain[1] << ',' << r.strain[2]
        << ',' << r.solid_fraction;
    for (double s : r.stress) {
      out << ',' << s;
    }
    out << ',' << r.pressure << ',' << r.deviatoric << ',' << r.coordination << ','
        << r.non_rattler_coordination << ',' << r.rattler_fraction << ',' << r.kinetic_energy << ','
        << r.unbalanced_force_ratio << ',' << r.friction << ',' << r.stage << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"jamjob: run one specimen job (JSON) and write its rows, specimens and summary"};
  std::string job_path, start_path, out_dir = "jamjob-out", checkpoint_path;
  std::int64_t checkpoint_every = 1'000'000;
  app.add_option("job", job_path, "job description (JSON)")->required();
  app.add_option("--start", start_path, "start from a saved specimen (.jamstate)")
      ->check(CLI::ExistingFile);
  app.add_option("--out", out_dir, "output folder (rows.csv, summary.json, NAME.jamstate)");
  app.add_option("--checkpoint", checkpoint_path,
                 "job-state file: resumed from when it exists, rewritten every --checkpoint-every "
                 "steps (the same command continues a killed job bit for bit)");
  app.add_option("--checkpoint-every", checkpoint_every, "steps between checkpoints")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  jam::core::Job job;
  std::optional<jam::core::State> start;
  try {
    job = jam::campaign::read_job_file(job_path);
    if (!start_path.empty()) {
      start = jam::core::read_state_file(start_path);
    }
  } catch (const std::exception& e) {
    std::cerr << "jamjob: " << e.what() << "\n";
    return 2;  // nothing written
  }

  nlohmann::json summary;
  summary["job"] = job_path;
  const auto begin = std::chrono::steady_clock::now();
  int status = 0;
  std::optional<jam::core::JobRunner> runner;
  try {
    if (!checkpoint_path.empty() && std::filesystem::exists(checkpoint_path)) {
      runner.emplace(job, jam::core::read_job_state_file(checkpoint_path));
      summary["resumed_from"] = checkpoint_path;
    } else {
      runner.emplace(job, start);
    }
    if (checkpoint_path.empty()) {
      runner->run_to_end();
    } else {
      while (!runner->run(checkpoint_every)) {
        jam::core::write_job_state_file(checkpoint_path, runner->save());
      }
      jam::core::write_job_state_file(checkpoint_path, runner->save());
    }
    summary["status"] = "done";
  } catch (const std::exception& e) {
    summary["status"] = "failed";
    summary["reason"] = e.what();
    std::cerr << "jamjob: " << e.what() << "\n";
    status = 1;
  }
  summary["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();

  std::filesystem::create_directories(out_dir);
  if (runner) {
    const jam::core::JobResult& result = runner->result();
    summary["steps"] = result.steps;
    for (const auto& o : result.outcomes) {
      summary["stages"].push_back({{"stage", o.stage}, {"outcome", o.outcome}, {"steps", o.steps}});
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
  }
  std::ofstream(std::filesystem::path(out_dir) / "summary.json") << summary.dump(2) << "\n";
  std::cout << summary.dump() << std::endl;
  return status;
}
