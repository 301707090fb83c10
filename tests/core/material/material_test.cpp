// Material parameters of the paper (SPEC §1, Table 1) and the stable time step of the contact law.

#include "material/material.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "integrate/time_step.hpp"
#include "particles/particles.hpp"

namespace jam::core {
namespace {

// Two grains of the paper's material (the critical step only looks at the smallest grain).
Particles paper_pair(const Material& m) {
  Eigen::Matrix3Xd c(3, 2);
  c << 0.0, 1.0e-3, 0.0, 0.0, 0.0, 0.0;
  return Particles::at_rest(c, m);
}

double relative(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

TEST(Material, DefaultsAreThePapersTable1) {
  const Material m;
  EXPECT_EQ(m.diameter, 1.7e-4);
  EXPECT_EQ(m.density, 2650.0);
  EXPECT_EQ(m.young_modulus, 0.5e9);
  EXPECT_EQ(m.stiffness_ratio, 0.5);
  EXPECT_EQ(m.normal_damping, 0.2);
  EXPECT_EQ(m.tangential_damping, 0.2);
  EXPECT_EQ(m.friction, 0.5);
  EXPECT_TRUE(m.no_tension);
  EXPECT_NO_THROW(m.validate());
}

TEST(Material, NormalStiffnessOfThePapersGrainIs66758_84NewtonPerMetre) {
  const Material m;
  const double kn = m.normal_stiffness(m.diameter, m.diameter);
  // SPEC §1: k_n = (π/2)·E·D* with D* = D/2, i.e. π·E·D/4 = 66 758.84 N/m.
  EXPECT_LT(relative(kn, 66758.84), 1e-6) << kn;
  EXPECT_LT(relative(kn, std::numbers::pi * m.young_modulus * m.diameter / 4.0), 1e-14);
  // κ = k_n/k_t = 0.5 read literally: k_t = 2·k_n = 133 517.69 N/m.
  EXPECT_LT(relative(m.tangential_stiffness(m.diameter, m.diameter), 133517.69), 1e-6);
  // Unequal grains use the reduced diameter D_g·D_b/(D_g + D_b).
  const double d1 = 1.0e-4, d2 = 3.0e-4;
  EXPECT_LT(relative(m.normal_stiffness(d1, d2),
                     0.5 * std::numbers::pi * m.young_modulus * d1 * d2 / (d1 + d2)),
            1e-14);
  EXPECT_EQ(m.normal_stiffness(d1, d2), m.normal_stiffness(d2, d1));
}

TEST(Material, GrainMassIsRhoPiDCubedOverSix) {
  const Material m;
  // SPEC §1: m = 6.816968e-9 kg.
  EXPECT_LT(relative(m.grain_mass(m.diameter), 6.816968e-9), 1e-6);
  const Particles p = paper_pair(m);
  EXPECT_LT(relative(1.0 / p.inverse_inertia[0], 0.4 * 6.816968e-9 * 8.5e-5 * 8.5e-5), 1e-6);
}

TEST(Material, CriticalTimeStepsMatchSpecSection1) {
  Material undamped;
  undamped.normal_damping = 0.0;
  undamped.tangential_damping = 0.0;
  const Particles p = paper_pair(undamped);
  const double m = undamped.grain_mass(undamped.diameter);
  const double kn = undamped.normal_stiffness(undamped.diameter, undamped.diameter);

  // Normal mode of a pair: Δt = 2/ω, ω = √(2k_n/m); SPEC quotes 4.5e-7 s (2 digits).
  const double normal = critical_time_step(undamped, p, false);
  EXPECT_LT(relative(normal, 2.0 / std::sqrt(2.0 * kn / m)), 1e-12);
  EXPECT_LT(relative(normal, 4.5e-7), 0.01) << normal;

  // Tangential–rotational mode, k_t = 2k_n: ω_t = √(7k_t/m); SPEC quotes 1.7e-7 s.
  const double tangential = critical_time_step(undamped, p, true);
  EXPECT_LT(relative(tangential, 2.0 / std::sqrt(7.0 * 2.0 * kn / m)), 1e-12);
  EXPECT_LT(relative(tangential, 1.7e-7), 0.01) << tangential;

  // κ = 2 (k_t = k_n/2): SPEC quotes 3.4e-7 s; the normal mode (4.5e-7 s) is then not limiting.
  Material soft = undamped;
  soft.stiffness_ratio = 2.0;
  EXPECT_LT(relative(critical_time_step(soft, p, true), 3.4e-7), 0.01);

  // Damping ratio 0.2 lowers both by √(1+β²) − β = 0.8198 (SPEC: ≈ 0.82).
  const Material damped;  // β_n = β_t = 0.2
  const double factor = std::sqrt(1.04) - 0.2;
  EXPECT_LT(relative(critical_time_step(damped, p, false) / normal, factor), 1e-12);
  EXPECT_LT(relative(critical_time_step(damped, p, true) / tangential, factor), 1e-12);
  EXPECT_LT(relative(factor, 0.82), 0.001);
}

TEST(Material, CriticalTimeStepUsesTheSmallestGrain) {
  const Material m;
  Eigen::Matrix3Xd c(3, 2);
  c << 0.0, 1.0e-3, 0.0, 0.0, 0.0, 0.0;
  Eigen::VectorXd r(2);
  r << 0.5 * m.diameter, 0.25 * m.diameter;
  const Particles mixed = Particles::at_rest(c, r, m);
  const Particles small = Particles::at_rest(c, Eigen::VectorXd::Constant(2, 0.25 * m.diameter), m);
  // k ∝ D and m ∝ D³: the limit scales as D; the mixed set is limited by its small grain.
  EXPECT_EQ(critical_time_step(m, mixed, true), critical_time_step(m, small, true));
  EXPECT_LT(relative(critical_time_step(m, small, true),
                     0.5 * critical_time_step(m, paper_pair(m), true)),
            1e-12);
  EXPECT_EQ(critical_time_step(m, Particles::at_rest(Eigen::Matrix3Xd(3, 0), m), true),
            std::numeric_limits<double>::infinity());
}

// validate() must reject a material whose field (of the given name) is bad, and name it.
void expect_rejected(double Material::*field, const std::string& name, double bad) {
  Material m;
  m.*field = bad;
  try {
    m.validate("material");
    ADD_FAILURE() << "validate() accepted " << name << " = " << bad;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("material." + name), std::string::npos)
        << "message does not name " << name << ": " << e.what();
  }
}

TEST(Material, ValidateRejectsBadFieldsNamingThem) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Field {
    double Material::*member;
    const char* name;
  };
  for (double bad : {0.0, -1.0e-4, nan, inf}) {
    for (const Field f :
         {Field{&Material::diameter, "diameter"}, Field{&Material::density, "density"},
          Field{&Material::young_modulus, "young_modulus"},
          Field{&Material::stiffness_ratio, "stiffness_ratio"}}) {
      expect_rejected(f.member, f.name, bad);
    }
  }
  for (double bad : {-0.1, 1.0, 1.5, nan}) {
    expect_rejected(&Material::normal_damping, "normal_damping", bad);
    expect_rejected(&Material::tangential_damping, "tangential_damping", bad);
  }
  for (double bad : {-0.5, nan, inf}) {
    expect_rejected(&Material::friction, "friction", bad);
  }
  // The prefix says where the material came from.
  Material m;
  m.density = -1.0;
  try {
    m.validate("campaign.json material");
    ADD_FAILURE() << "validate() accepted a negative density";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("campaign.json material.density"), std::string::npos)
        << e.what();
  }
  // Boundary values that are allowed.
  Material ok;
  ok.normal_damping = 0.0;
  ok.tangential_damping = 0.999;
  ok.friction = 0.0;
  EXPECT_NO_THROW(ok.validate());
  EXPECT_FALSE((Material{.normal_damping = 0.0, .tangential_damping = 0.0}).damped());
}

}  // namespace
}  // namespace jam::core
