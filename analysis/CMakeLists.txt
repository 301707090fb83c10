# Post-processing: free functions over plain data (std::vector, Eigen) and core's public types
# (State, Simulation) for the viewer exports. No MPI, no HDF5.
add_library(jam_analysis
  fit/levenberg_marquardt.cpp
  jamming/jamming_fit.cpp
  jamming/threshold_jamming_density.cpp
  jamming/minimal_jamming_density.cpp
  critical/steady_state.cpp
  critical/critical_state_line.cpp
  critical/compression_line_distance.cpp
  envelope/octahedral_plane.cpp
  envelope/failure_criteria.cpp
  envelope/failure_envelopes.cpp
  envelope/stress_ratio.cpp
  export/atomic_text_file.cpp
  export/exported_grains.cpp
  export/vtu_file.cpp
  export/lammps_dump.cpp
  export/lammps_data.cpp
)
add_library(jam::analysis ALIAS jam_analysis)
target_include_directories(jam_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jam_analysis PUBLIC Eigen3::Eigen jam::core)

# The campaign's answers from a store (reads it through campaign/'s StoreReader).
add_library(jam_analysis_report
  report/campaign_analysis.cpp
  report/answers.cpp
  report/answer_errors.cpp
  report/report_files.cpp
  report/figures.cpp
  report/output_manifest.cpp)
add_library(jam::analysis_report ALIAS jam_analysis_report)
target_include_directories(jam_analysis_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jam_analysis_report PUBLIC jam::analysis jam::campaign)

# Stores of one campaign with one knob changed, compared with a reference store: accuracy
# against cost.
add_library(jam_analysis_compare
  compare/paired_differences.cpp
  compare/pareto_front.cpp
  compare/store_comparison.cpp
  compare/compare_files.cpp
  compare/compare_figure.cpp)
add_library(jam::analysis_compare ALIAS jam_analysis_compare)
target_link_libraries(jam_analysis_compare PUBLIC jam::analysis_report)

add_executable(jamanalyze jamanalyze.cpp)
target_link_libraries(jamanalyze PRIVATE jam::analysis_compare jam::cli)
