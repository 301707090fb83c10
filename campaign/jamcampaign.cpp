/// @file
/// jamcampaign: runs a campaign of specimen jobs over MPI ranks into one HDF5 store; the same
/// command resumes an interrupted campaign. --dry-run plans it, --status watches it.

#include <mpi.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

#include "cli/usage.hpp"
#include "plan/campaign_plan.hpp"
#include "plan/cost_calibration.hpp"
#include "plan/plan_summary.hpp"
#include "run/campaign_run.hpp"
#include "run/interrupts.hpp"
#include "run/startup_check.hpp"
#include "run/status_report.hpp"
#include "run/store_path.hpp"
#include "version/build_info.hpp"

namespace {

using jam::campaign::ExitStatus;

/// What the command line asks for.
struct Request {
  std::string campaign_path, status_store, calibration_store, format = "text";
  jam::campaign::RunOptions options;
  bool dry_run = false;
  bool watch = false;        ///< with --status: redraw until the campaign stops
  bool store_given = false;  ///< --store on the command line (an empty one is refused)
  int planned_ranks = 0;     ///< 0: this run's ranks
  int cores = 0;             ///< for the suggested sbatch line; 0: as many as help
};

// A finite number > 0: NaN passes CLI::PositiveNumber and would disable checkpoints.
const CLI::Validator finite_positive(
    [](const std::string& text) {
      double x = 0.0;
      return CLI::detail::lexical_cast(text, x) && std::isfinite(x) && x > 0.0
                 ? std::string()
                 : "expected a finite number > 0, not " + text;
    },
    "POSITIVE");

void describe_command_line(CLI::App& app, Request& r) {
  app.add_option("campaign", r.campaign_path, "campaign file (JSON)");
  app.add_option("--store", r.options.store_path,
                 "store file (default: <campaign name>.h5 in the current folder)");
  app.add_flag("--dry-run", r.dry_run,
               "plan the campaign (jobs, critical path, wall time on P ranks, store size, an "
               "sbatch line); run nothing");
  app.add_option("--format", r.format,
                 "how the plan (or --status) is printed: text, or json (one object)")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  app.add_option("--ranks", r.planned_ranks, "with --dry-run: plan for this many ranks")
      ->check(CLI::PositiveNumber);
  app.add_option("--cores", r.cores, "with --dry-run: the sbatch line for at most this many cores")
      ->check(CLI::PositiveNumber);
  app.add_option("--calibrate", r.calibration_store,
                 "with --dry-run: refit the cost model from a finished store (its jobs' stages' "
                 "steps and its measured throughput) and plan with it");
  app.add_option("--status", r.status_store,
                 "print the progress of the campaign writing (or having written) this store: "
                 "done, running, failed, remaining, throughput, time left; read-only");
  app.add_flag("--watch", r.watch,
               "with --status: print it again every --status-seconds until the campaign is no "
               "longer running (Ctrl-C stops watching)");
  app.add_option("--checkpoint-seconds", r.options.checkpoint_seconds,
                 "wall time between a running job's checkpoints [s]")
      ->check(finite_positive)
      ->capture_default_str();
  app.add_option("--status-seconds", r.options.status_seconds, "wall time between status lines [s]")
      ->check(finite_positive)
      ->capture_default_str();
}

// Returns an error message when the options do not make one request.
std::string inconsistency(const Request& r) {
  if (!r.status_store.empty()) {
    return r.campaign_path.empty() ? "" : "--status takes a store, not a campaign file";
  }
  if (r.watch) {
    return "--watch watches a --status STORE";
  }
  if (r.campaign_path.empty()) {
    return "a campaign file is required (or --status STORE)";
  }
  if (!r.dry_run && (!r.calibration_store.empty() || r.planned_ranks > 0 || r.cores > 0)) {
    return "--calibrate, --ranks and --cores plan a campaign: they need --dry-run";
  }
  return "";
}

int plan_and_run(Request& r, int rank, int ranks) {
  jam::campaign::CampaignPlan plan;
  jam::campaign::CostModel model = jam::campaign::calibrated_cost_model();
  try {
    plan = jam::campaign::read_campaign_file(r.campaign_path);
    if (!r.calibration_store.empty()) {
      // Its table on stderr under --format json, so that stdout stays one JSON object.
      std::ostream& table = r.format == "json" ? std::cerr : std::cout;
      model =
          jam::campaign::calibrate_cost_model(r.calibration_store, rank == 0 ? &table : nullptr);
    }
    if (r.options.store_path.empty() && !r.store_given) {
      r.options.store_path = plan.name + ".h5";
    }
    // One spelling for every path to the same store: a symbolic link or ".." cannot give two
    // masters two locks on one store.
    r.options.store_path = jam::campaign::resolved_store_path(r.options.store_path);
  } catch (const std::exception& e) {
    if (rank == 0) {
      std::cerr << "jamcampaign: " << e.what() << std::endl;
    }
    return ExitStatus::bad_input;
  }
  const jam::campaign::PlanRequest planning{r.planned_ranks > 0 ? r.planned_ranks : ranks, r.cores,
                                            r.options.store_path, r.campaign_path};
  if (rank == 0) {
    const auto estimate = jam::campaign::estimate_plan(plan, model, planning);
    if (r.format == "json") {
      std::cout << jam::campaign::plan_summary_json(plan, estimate).dump(1) << std::endl;
    } else {
      jam::campaign::print_plan_summary(std::cout, plan, estimate, r.dry_run);
    }
  }
  if (r.dry_run) {
    return ExitStatus::complete;
  }
  try {
    return jam::campaign::run_campaign(plan, r.options, MPI_COMM_WORLD);
  } catch (const std::exception& e) {
    // The job files keep every finished job and every checkpoint: the same command resumes.
    std::cerr << "jamcampaign: rank " << rank << ": " << e.what()
              << " (stopping all ranks; run the same command to resume)" << std::endl;
    MPI_Abort(MPI_COMM_WORLD, ExitStatus::error);
    return ExitStatus::error;
  }
}

}  // namespace

// What each exit status means (--help shows it).
constexpr const char* exit_statuses =
    "0 complete; 1 complete with failed jobs; 2 bad input (nothing written; a "
    "command-line error too); 3 interrupted by SIGTERM, SIGUSR1, SIGINT or SIGHUP (every running "
    "job "
    "checkpointed: run the same command to resume; under mpirun use jamcampaign-mpirun for "
    "status 3); 4 another error.";

int main(int argc, char** argv) {
  // The store is written through MPI-IO on one rank. Open MPI 4.1's own MPI-IO (OMPIO) cannot
  // reopen a file whose name is one character and overflows a buffer on names of 240 bytes or
  // more; ROMIO has neither fault. Open MPI takes it when OMPIO is excluded; a user's choice of
  // OMPI_MCA_io stands, and other MPIs ignore the variable.
  ::setenv("OMPI_MCA_io", "^ompio", 0);
  // A run that cannot start says why, with status 4: MPI would end with its own 1.
  if (const std::string problem = jam::campaign::temporary_folder_problem(); !problem.empty()) {
    std::cerr << "jamcampaign: cannot start: " << problem << std::endl;
    return ExitStatus::error;
  }
  // Rank 0 runs jobs on a second thread that never calls MPI: MPI from the main thread only.
  int threading = MPI_THREAD_SINGLE;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &threading);
  // First of all: a time-limit warning during planning must checkpoint-and-stop, not kill.
  jam::campaign::catch_interrupts();
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const auto finish = [](int status) {
    MPI_Finalize();
    return status;
  };
  if (threading < MPI_THREAD_FUNNELED) {
    if (rank == 0) {
      std::cerr << "jamcampaign: this MPI library does not provide MPI_THREAD_FUNNELED, which "
                   "rank 0 needs to run jobs beside the master"
                << std::endl;
    }
    return finish(ExitStatus::error);
  }

  CLI::App app{"jamcampaign: run (or resume) a DEM campaign into one HDF5 store"};
  jam::cli::describe_program(app, jam::core::version_text("jamcampaign"), exit_statuses);
  Request request;
  describe_command_line(app, request);
  if (const auto status = jam::cli::parse_command_line(app, argc, argv, rank == 0)) {
    return finish(*status);
  }
  request.store_given = app.count("--store") > 0;
  if (const std::string wrong = inconsistency(request); !wrong.empty()) {
    if (rank == 0) {
      std::cerr << "jamcampaign: " << wrong << "\nRun with --help for more information."
                << std::endl;
    }
    return finish(jam::cli::usage_error);
  }
  if (!request.status_store.empty()) {
    if (request.watch) {
      jam::campaign::catch_interrupts();
    }
    const jam::campaign::StatusRequest status{request.format == "json", request.watch,
                                              request.options.status_seconds};
    return finish(rank == 0 ? jam::campaign::print_store_status(std::cout, std::cerr,
                                                                request.status_store, status)
                            : ExitStatus::complete);
  }
  return finish(plan_and_run(request, rank, ranks));
}
