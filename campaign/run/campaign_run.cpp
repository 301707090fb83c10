#include "run/campaign_run.hpp"

#include <iostream>

#include "run/interrupts.hpp"
#include "run/local_worker.hpp"
#include "run/master.hpp"
#include "run/worker_ranks.hpp"

namespace jam::campaign {

namespace {

// The master's loop: hands ready jobs to idle workers (rank 0's own thread included), records
// their reports, and on a signal has every running job checkpointed before it returns.
int lead(const CampaignPlan& plan, const RunOptions& options, Workers& workers) {
  Master master(plan, options, workers.count());
  master.announce();
  bool stopping = false;
  const auto stop = [&] {
    if (!stopping) {
      stopping = true;
      workers.stop_all();
    }
  };
  for (;;) {
    if (interrupt_requested()) {
      stop();
    }
    for (int rank = 0; rank < workers.count() && !stopping; ++rank) {
      if (!workers.idle(rank)) {
        continue;
      }
      const auto job = master.hand_out(rank);
      if (!job) {
        break;
      }
      workers.start(rank, *job);
    }
    if (!workers.any_busy()) {
      break;
    }
    const auto [rank, report] = workers.wait([&] {
      master.inform_watchers();
      if (interrupt_requested()) {
        stop();
      }
    });
    master.record(rank, report);
    if (report.execution.end == ExecutionEnd::interrupted) {
      // A signal that reached one worker stops the whole campaign (else the job would come back).
      stop();
    }
  }
  return master.finish();
}

// What is at the store path and is not this campaign's store, a store in use, or a folder this
// process may not write: refused before any job was handed out.
int refuse(const StoreError& e, int status) {
  std::cerr << "jamcampaign: " << e.what() << std::endl;
  return status;
}

int run_rank_zero(const CampaignPlan& plan, const RunOptions& options, MPI_Comm comm) {
  LocalWorker local(plan, options.store_path, options.checkpoint_seconds,
                    live_seconds(options.status_seconds));
  Workers workers(local, comm);
  int status = ExitStatus::complete;
  try {
    // Refused before anything is written beside it (no lock file, no job folder).
    inspect_store(options.store_path, plan);
    status = lead(plan, options, workers);
  } catch (const StoreMismatch& e) {
    status = refuse(e, ExitStatus::bad_input);
  } catch (const StoreBusy& e) {
    status = refuse(e, ExitStatus::error);
  } catch (const StoreUnwritable& e) {
    status = refuse(e, ExitStatus::error);
  }
  workers.release_all();
  return status;
}

}  // namespace

int run_campaign(const CampaignPlan& plan, const RunOptions& options, MPI_Comm comm) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  if (ranks > 1) {
    remember_launcher();
  }
  int status = ExitStatus::complete;
  if (rank == 0) {
    status = run_rank_zero(plan, options, comm);
  } else {
    serve_jobs(plan, options, comm);
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, comm);
  return status;
}

}  // namespace jam::campaign
