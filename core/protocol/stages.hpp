#pragma once
/// @file
/// The stages of a specimen job (paper §3–5, SPEC §4), as plain parameter records.

#include <cstdint>
#include <string>
#include <variant>

namespace jam::core {

/// Random insertion of N = round(φ_0·L³/V_grain) grains, overlaps allowed, in a cube of side L.
struct InsertStage {
  double solid_fraction = 0.5;  ///< φ_0 (0, 0.74)
  double side = 4e-3;           ///< cube side L [m]
  std::uint64_t seed = 1;       ///< positions are a pure function of the seed
};

/// How a relaxation removes energy.
enum class RelaxMethod {
  /// The contact law's own dashpots only, as in the paper's "left to reach equilibrium";
  /// velocities are kept at the end.
  dynamic,
  /// Dashpots plus a global drag: fluctuating velocities and spins decay as exp(−viscous_rate·t)
  /// between contacts too; velocities are kept at the end.
  viscous,
  /// FIRE energy minimisation (Bitzek et al., PRL 97:170201, 2006) at the fixed time step (no
  /// step adaptation): velocities are mixed towards the forces while power F·v is positive and
  /// zeroed when it is not; velocities and spins are zeroed at the end.
  fire,
  /// Dashpots plus a PFC-style local damping: after each step, every component of a grain's
  /// velocity moves towards zero by local_damping·|F|·Δt/m of the same component of the net
  /// force F, and of its spin by local_damping·|T|·Δt/I, never past zero, so it only removes
  /// energy, and only from grains that feel a net force; velocities are kept at the end.
  local,
};

/// Relaxation at constant volume and a given friction until equilibrium.
struct RelaxStage {
  double friction = 0.0;
  RelaxMethod method = RelaxMethod::dynamic;
  /// Jammed equilibrium: a load-bearing network (grains left after rattler removal) with the mean
  /// unbalanced-force ratio below this (PFC's customary 1e-5).
  double force_ratio = 1e-5;
  /// Unjammed equilibrium: no load-bearing network and the rms fluctuating speed per diameter
  /// below this [1/s] (1/s: slower than the relative motion of the paper's 1/s loading).
  double gas_speed_per_diameter = 1.0;
  std::int64_t check_interval = 1000;   ///< steps between equilibrium checks
  std::int64_t max_steps = 20'000'000;  ///< the stage ends with outcome "step_limit" beyond
  /// While the largest overlap exceeds large_overlap (of the contact distance), no grain moves more
  /// than displacement_cap·D per step (its fluctuating velocity is scaled down).
  double large_overlap = 0.05;
  double displacement_cap = 0.01;
  double viscous_rate = 1e4;   ///< viscous: drag rate [1/s]
  double local_damping = 0.7;  ///< local: the fraction α of the net force (PFC's default 0.7)
};

/// Switches the friction coefficient (μ = 0, μ_0, 0.5 in the paper).
struct SetFrictionStage {
  double friction = 0.5;
};

/// Isotropic compression (rate > 0) or expansion (rate < 0) at a true strain rate per axis, until
/// the first of the set targets is reached.
struct IsotropicStage {
  double strain_rate = 1.0;            ///< ε̇ per axis [1/s], compression positive
  double target_solid_fraction = 0.0;  ///< stop when φ crosses it (0: unset)
  double target_pressure = 0.0;        ///< stop when p/E crosses it, from either side (0: unset)
  double target_strain = 0.0;  ///< stop at this |volumetric true strain| of the stage (0: unset)
  /// The stage also ends (outcome "solid_fraction_limit") when φ leaves these bounds: an
  /// expanded gas never reaches a target pressure.
  double minimum_solid_fraction = 0.3;
  double maximum_solid_fraction = 0.72;
  std::int64_t check_interval = 100;  ///< steps between target checks
  /// The loading also ends (outcome "step_limit") after this many steps: a strain rate too slow
  /// to reach any target within a run ends instead of running for ever.
  std::int64_t max_steps = 1'000'000'000;
  bool relax_after = false;  ///< then relax at constant volume and the current friction
  RelaxStage relax;          ///< how, when relax_after
};

/// Isochoric shear with intermediate principal strain-rate ratio b (SPEC §2).
struct ShearStage {
  double b = 0.0;                      ///< (ε̇_2 − ε̇_3)/(ε̇_1 − ε̇_3) in [0, 1]
  double axial_rate = 1.0;             ///< ε̇_1 [1/s], compression positive
  double minimum_axial_strain = 0.30;  ///< never stop before this ε_1 of the stage
  double maximum_axial_strain = 0.60;  ///< always stop here
  double window = 0.05;                ///< stationarity window in ε_1
  double tolerance = 0.05;  ///< p and q constant over the window to this (constant_over_window)
  double liquefied_pressure = 1e-6;    ///< p/E below this over the whole window: liquefied
  std::int64_t check_interval = 1000;  ///< steps between stationarity checks
};

/// Keeps the full state under a name (what a shear job starts from).
struct SaveStage {
  std::string name = "specimen";
};

/// One stage of a job.
using Stage =
    std::variant<InsertStage, RelaxStage, SetFrictionStage, IsotropicStage, ShearStage, SaveStage>;

/// The strain rates (compression positive) of isochoric shear with ratio b and axial rate ε̇_1:
/// ε̇_3 = −ε̇_1(1+b)/(2−b), ε̇_2 = ε̇_1(2b−1)/(2−b).
struct ShearRates {
  double axial, intermediate, lateral;
};
ShearRates shear_rates(double b, double axial_rate);

}  // namespace jam::core
