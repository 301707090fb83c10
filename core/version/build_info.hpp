#pragma once
/// @file
/// What a binary was built from: the project's version and git revision and the libraries'
/// versions, for --version and for the files the binaries write.

#include <string>

namespace jam::core {

/// The project's version, e.g. "0.1.0" (CMake's project(VERSION)).
const char* project_version();

/// The git revision of the source at build time ("b66dee9", "b66dee9-dirty" with uncommitted
/// changes), or "unknown" outside a git checkout.
const char* git_revision();

/// The --version text of program: "PROGRAM VERSION (git REVISION)" and a line naming the HDF5,
/// MPI, Eigen and compiler versions the project was built with.
std::string version_text(const std::string& program);

}  // namespace jam::core
