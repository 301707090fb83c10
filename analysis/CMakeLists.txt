# Post-processing: free functions over plain data (std::vector, Eigen) and core's public types
# (State, Simulation) for the viewer exports. No MPI, no HDF5.
jam_library(analysis
  SOURCES
  fit/levenberg_marquardt.cpp
  jamming/jamming_fit.cpp
  jamming/threshold_jamming_density.cpp
  jamming/minimal_jamming_density.cpp
  critical/steady_state.cpp
  critical/critical_state_line.cpp
  critical/loosest_jammed_line.cpp
  critical/line_coincidence.cpp
  statistics/student_t.cpp
  envelope/octahedral_plane.cpp
  envelope/failure_criteria.cpp
  envelope/failure_envelopes.cpp
  envelope/stress_ratio.cpp
  export/atomic_text_file.cpp
  export/exported_grains.cpp
  export/exported_contacts.cpp
  export/vtu_file.cpp
  export/lammps_dump.cpp
  export/lammps_data.cpp
  LINKS Eigen3::Eigen jam::core)

# The campaign's answers from a store (reads it through campaign/'s StoreReader).
jam_library(analysis_report
  SOURCES
  report/campaign_analysis.cpp
  report/answers.cpp
  report/answer_errors.cpp
  report/report_files.cpp
  report/figures.cpp
  report/output_manifest.cpp
  LINKS jam::analysis jam::campaign)

# Stores of one campaign with one knob changed, compared with a reference store: accuracy
# against cost.
jam_library(analysis_compare
  SOURCES
  compare/paired_differences.cpp
  compare/pareto_front.cpp
  compare/store_comparison.cpp
  compare/compare_files.cpp
  compare/compare_figure.cpp
  LINKS jam::analysis_report)

add_executable(jamanalyze jamanalyze.cpp)
target_link_libraries(jamanalyze PRIVATE jam::analysis_compare jam::cli)
