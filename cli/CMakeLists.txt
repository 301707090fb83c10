# What every binary's main() shares: command-line parsing with the project's exit statuses.
add_library(jam_cli INTERFACE)
add_library(jam::cli ALIAS jam_cli)
target_include_directories(jam_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(jam_cli INTERFACE CLI11::CLI11)
