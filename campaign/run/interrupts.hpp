#pragma once
/// @file
/// SIGTERM and SIGUSR1 (how SLURM and mpirun announce a time limit or preemption), SIGINT and
/// SIGHUP (a closed terminal; not when started under nohup) become a request to checkpoint and
/// stop.

namespace jam::campaign {

/// Installs the handlers (once per process).
void catch_interrupts();

/// True once one of the signals has arrived.
bool interrupt_requested();

/// Remembers this process's parent (mpirun's or srun's daemon) as the launcher.
void remember_launcher();

/// True when the launcher remembered has died (this process was re-parented): killed with
/// SIGKILL, mpirun leaves its ranks running, and nothing else would stop them.
bool launcher_lost();

}  // namespace jam::campaign
