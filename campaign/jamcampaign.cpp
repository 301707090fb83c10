/// @file
/// jamcampaign: runs a campaign of specimen jobs over MPI ranks into one HDF5 store; the same
/// command resumes an interrupted campaign.

#include <mpi.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>

#include "plan/campaign_plan.hpp"
#include "plan/plan_summary.hpp"
#include "run/campaign_run.hpp"
#include "run/interrupts.hpp"
#include "run/store_path.hpp"
#include "store/store.hpp"
#include "version/build_info.hpp"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  // First of all: a time-limit warning during planning must checkpoint-and-stop, not kill.
  jam::campaign::catch_interrupts();
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const auto finish = [](int status) {
    MPI_Finalize();
    return status;
  };

  CLI::App app{"jamcampaign: run (or resume) a DEM campaign into one HDF5 store"};
  app.set_version_flag("--version", jam::core::version_text("jamcampaign"));
  app.footer(
      "Exit status: 0 complete; 1 complete with failed jobs; 2 bad input (nothing written; a "
      "command-line error too); 3 interrupted by SIGTERM, SIGUSR1 or SIGINT (every running job "
      "checkpointed: run the same command to resume); 4 another error.");
  std::string campaign_path;
  jam::campaign::RunOptions options;
  bool dry_run = false;
  std::string format = "text";
  app.add_option("campaign", campaign_path, "campaign file (JSON)")->required();
  app.add_option("--store", options.store_path,
                 "store file (default: <campaign name>.h5 in the current folder)");
  app.add_flag("--dry-run", dry_run, "list the expanded jobs and the cost estimate; run nothing");
  app.add_option("--format", format, "how the plan is printed: text, or json (one object)")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  // A finite number > 0: NaN passes CLI::PositiveNumber and would disable checkpoints.
  const CLI::Validator finite_positive(
      [](const std::string& text) {
        double x = 0.0;
        return CLI::detail::lexical_cast(text, x) && std::isfinite(x) && x > 0.0
                   ? std::string()
                   : "expected a finite number > 0, not " + text;
      },
      "POSITIVE");
  app.add_option("--checkpoint-seconds", options.checkpoint_seconds,
                 "wall time between a running job's checkpoints [s]")
      ->check(finite_positive)
      ->capture_default_str();
  app.add_option("--status-seconds", options.status_seconds, "wall time between status lines [s]")
      ->check(finite_positive)
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = rank == 0 ? app.exit(e) : (e.get_exit_code() == 0 ? 0 : 2);
    return finish(status == 0 ? 0 : jam::campaign::ExitStatus::bad_input);
  }

  jam::campaign::CampaignPlan plan;
  try {
    plan = jam::campaign::read_campaign_file(campaign_path);
  } catch (const std::exception& e) {
    if (rank == 0) {
      std::cerr << "jamcampaign: " << e.what() << std::endl;
    }
    return finish(jam::campaign::ExitStatus::bad_input);
  }
  if (options.store_path.empty()) {
    options.store_path = plan.name + ".h5";
  }
  try {
    // One spelling for every path to the same store: a symbolic link or ".." cannot give two
    // masters two locks on one store.
    options.store_path = jam::campaign::resolved_store_path(options.store_path);
  } catch (const std::exception& e) {
    if (rank == 0) {
      std::cerr << "jamcampaign: --store " << e.what() << std::endl;
    }
    return finish(jam::campaign::ExitStatus::bad_input);
  }
  if (rank == 0 && format == "json") {
    std::cout << jam::campaign::plan_summary_json(plan).dump(1) << std::endl;
  } else if (rank == 0) {
    jam::campaign::print_plan_summary(std::cout, plan, ranks, dry_run);
  }
  if (dry_run) {
    return finish(jam::campaign::ExitStatus::complete);
  }
  try {
    return finish(jam::campaign::run_campaign(plan, options, MPI_COMM_WORLD));
  } catch (const std::exception& e) {
    // The job files keep every finished job and every checkpoint: the same command resumes.
    std::cerr << "jamcampaign: rank " << rank << ": " << e.what()
              << " (stopping all ranks; run the same command to resume)" << std::endl;
    MPI_Abort(MPI_COMM_WORLD, jam::campaign::ExitStatus::error);
    return jam::campaign::ExitStatus::error;
  }
}
