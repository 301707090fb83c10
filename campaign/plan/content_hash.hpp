#pragma once
/// @file
/// Content hashes of canonical JSON and seeded draws: the identities and random parameters of a
/// campaign are pure functions of its file.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace jam::campaign {

/// 64-bit FNV-1a of the bytes, as 16 lower-case hex digits (job and campaign identities).
std::string content_hash(std::string_view bytes);

/// The identity of a job: content_hash of the canonical JSON of {job description, its start,
/// results version}, or of {job, start} alone for results version 1 (how version 1 hashed it).
std::string job_hash(const nlohmann::json& job, const nlohmann::json& start, int results_version);

/// A number in [0, 1) that depends only on (seed, set, parameter, index): the same campaign file
/// draws the same values whatever the order of expansion. splitmix64 over FNV-1a of the key.
double seeded_draw(std::uint64_t seed, std::string_view set, std::string_view parameter,
                   std::uint64_t index);

}  // namespace jam::campaign
