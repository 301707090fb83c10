#pragma once
/// @file
/// What must hold before MPI starts, checked so that a run which cannot start says why and ends
/// with status 4 (an error, resubmitted by the sbatch script) instead of MPI's own status 1,
/// which means "complete with failed jobs".

#include <string>

namespace jam::campaign {

/// Empty when the folder Open MPI keeps its session files in (TMPDIR, else TEMP, else TMP, else
/// /tmp) is a folder this process may write; else what is wrong with it, naming the variable.
std::string temporary_folder_problem();

}  // namespace jam::campaign
