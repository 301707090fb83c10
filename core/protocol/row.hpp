#pragma once
/// @file
/// One recorded row and the one list of its columns: name, unit and meaning of each quantity.
/// Every writer and reader of rows (the job runner's finiteness check, job-state files, the
/// store's row datasets, jamjob's rows.csv, the store digest) walks this list, so a quantity has
/// one name everywhere and a new one is added here only.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <type_traits>

#include "observe/observation.hpp"

namespace jam::core {

/// One recorded row (SPEC §3 quantities; stresses normalised by E, compression positive).
struct Row {
  std::int64_t step = 0;
  double time = 0.0;                                 ///< [s]
  Eigen::Vector3d strain = Eigen::Vector3d::Zero();  ///< true strains ε_1..3
  double solid_fraction = 0.0;                       ///< φ
  std::array<double, 6> stress{};         ///< σ/E: xx, yy, zz, xy, xz, yz (symmetric part)
  double pressure = 0.0;                  ///< p' = p/E
  double deviatoric = 0.0;                ///< q/E
  double coordination = 0.0;              ///< Z
  double non_rattler_coordination = 0.0;  ///< Z⁴
  double rattler_fraction = 0.0;
  double fabric_anisotropy = 0.0;       ///< F_a of the load-bearing contacts' normals [-]
  double kinetic_energy = 0.0;          ///< [J]
  double unbalanced_force_ratio = 0.0;  ///< [-]
  double friction = 0.0;                ///< μ in force
  std::int32_t stage = 0;               ///< index of the stage that recorded it

  /// The row of an observation (stresses divided by young_modulus [Pa]).
  static Row of(const Observation& o, double young_modulus, std::int32_t stage);
};

/// The format of the rows this build writes, raised when a column is added:
/// - 1: until 2026-12-20;
/// - 2: adds fabric_anisotropy.
inline constexpr int row_format_version = 2;

/// What a column is: its name (the store's dataset, the CSV header, the job-state field), its
/// unit ("1": dimensionless) and its meaning. checkpoint_name_before is the name job-state files
/// used for it before the names were unified (read from old files only), or nullptr. since is the
/// row format that added it: rows written in an earlier format do not have it, and read it as
/// NaN (not recorded).
struct RowColumn {
  const char* name;
  const char* unit;
  const char* meaning;
  const char* checkpoint_name_before = nullptr;
  int since = 1;
};

/// Whether rows written in row format `format` hold column c.
inline bool column_in_format(const RowColumn& c, int format) {
  return c.since <= format;
}

/// The type a column of a Row member type is stored as in files: int64 for the integer
/// columns (step, stage), double for the rest.
template <class Member>
using StoredColumnType =
    std::conditional_t<std::is_integral_v<std::remove_cvref_t<Member>>, std::int64_t, double>;

/// Calls v(column, field) for every column in the fixed order of the store digest, where field
/// is a callable giving the column's member of a Row (or const Row) by reference: int64 step,
/// int32 stage, double for the rest.
template <class Visitor>
void visit_row_columns(Visitor&& v) {
  v(
      RowColumn{"step", "1", "time step index"}, [](auto& r) -> auto& { return r.step; });
  v(
      RowColumn{"time", "s", "simulated time"}, [](auto& r) -> auto& { return r.time; });
  v(
      RowColumn{"strain_1", "1", "true strain along x, compression positive"},
      [](auto& r) -> auto& { return r.strain[0]; });
  v(
      RowColumn{"strain_2", "1", "true strain along y, compression positive"},
      [](auto& r) -> auto& { return r.strain[1]; });
  v(
      RowColumn{"strain_3", "1", "true strain along z, compression positive"},
      [](auto& r) -> auto& { return r.strain[2]; });
  v(
      RowColumn{"solid_fraction", "1", "phi = N pi D^3 / (6 V)"},
      [](auto& r) -> auto& { return r.solid_fraction; });
  v(
      RowColumn{"stress_xx", "1", "Love stress / E, compression positive", "stress_0"},
      [](auto& r) -> auto& { return r.stress[0]; });
  v(
      RowColumn{"stress_yy", "1", "Love stress / E, compression positive", "stress_1"},
      [](auto& r) -> auto& { return r.stress[1]; });
  v(
      RowColumn{"stress_zz", "1", "Love stress / E, compression positive", "stress_2"},
      [](auto& r) -> auto& { return r.stress[2]; });
  v(
      RowColumn{"stress_xy", "1", "Love stress / E (symmetric part)", "stress_3"},
      [](auto& r) -> auto& { return r.stress[3]; });
  v(
      RowColumn{"stress_xz", "1", "Love stress / E (symmetric part)", "stress_4"},
      [](auto& r) -> auto& { return r.stress[4]; });
  v(
      RowColumn{"stress_yz", "1", "Love stress / E (symmetric part)", "stress_5"},
      [](auto& r) -> auto& { return r.stress[5]; });
  v(
      RowColumn{"p", "1", "mean stress p' = tr(sigma)/3 / E", "pressure"},
      [](auto& r) -> auto& { return r.pressure; });
  v(
      RowColumn{"q", "1", "deviatoric stress q = sqrt(3 J2) / E", "deviatoric"},
      [](auto& r) -> auto& { return r.deviatoric; });
  v(
      RowColumn{"z", "1", "coordination number Z = 2 contacts / N", "coordination"},
      [](auto& r) -> auto& { return r.coordination; });
  v(
      RowColumn{"z4", "1",
                "coordination without rattlers (fewer than 4 contacts, removed repeatedly)",
                "non_rattler_coordination"},
      [](auto& r) -> auto& { return r.non_rattler_coordination; });
  v(
      RowColumn{"rattler_fraction", "1", "fraction of grains that are rattlers"},
      [](auto& r) -> auto& { return r.rattler_fraction; });
  v(
      RowColumn{"fabric_anisotropy", "1",
                "deviatoric fabric F_a = sqrt(3/2 a:a), a = 15/2 (phi - I/3), phi the mean n n of "
                "contacts between load-bearing grains (0 without such contacts)",
                nullptr, 2},
      [](auto& r) -> auto& { return r.fabric_anisotropy; });
  v(
      RowColumn{"kinetic_energy", "J",
                "kinetic energy of the fluctuating motion (translation + rotation)"},
      [](auto& r) -> auto& { return r.kinetic_energy; });
  v(
      RowColumn{"unbalanced_force_ratio", "1", "mean |net force| / mean |contact force|"},
      [](auto& r) -> auto& { return r.unbalanced_force_ratio; });
  v(
      RowColumn{"friction", "1", "friction coefficient in force"},
      [](auto& r) -> auto& { return r.friction; });
  v(
      RowColumn{"stage", "1", "index of the stage that recorded the row"},
      [](auto& r) -> auto& { return r.stage; });
}

/// The name of the first column of r that is not finite (NaN or ±inf), or nullptr.
const char* first_non_finite(const Row& r);

}  // namespace jam::core
