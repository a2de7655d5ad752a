// `xstiff modes --motor-inertia B`: the 2n modes of the double pendulum with motors (Spong's
// model, dynamics/motor_modes.h) through the CLI: K = λ·M with B = β·M is one frequency,
// √(λ(1 + 1/β)); a diagonal B splits it; a bad B is refused naming the flag.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace xstiff {
namespace {

nlohmann::json Json(const test::CliResult& r) { return nlohmann::json::parse(r.output.substr(r.output.find('{'))); }

const std::string kPendulum = test::SourcePath("models/double_pendulum.xml");
const std::string kScaled = "modes " + kPendulum + " --stiffness scaled_inertia --lambda 50 ";

std::vector<double> NonZeroOmegas(const nlohmann::json& motor) {
  std::vector<double> omegas;
  for (const auto& mode : motor["modes"]) {
    if (!mode["zero"].get<bool>()) omegas.push_back(mode["omega_rad_s"].get<double>());
  }
  return omegas;
}

TEST(ModesMotor, ScaledMotorInertiaIsOneFrequencyAtTheClosedForm) {
  const double expected = std::sqrt(50 * (1 + 1 / 0.5));  // √150 = 12.247 rad/s
  for (const char* at : {"0,0", "0.3,0.8"}) {
    const test::CliResult r = test::RunCli(kScaled + "--at " + at + " --motor-inertia scaled:0.5 --json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json motor = Json(r)["motor_modes"];
    ASSERT_EQ(motor["modes"].size(), 4u) << at;
    EXPECT_EQ(motor["zero_modes"].get<int>(), 2) << at;
    const std::vector<double> omegas = NonZeroOmegas(motor);
    ASSERT_EQ(omegas.size(), 2u);
    for (double omega : omegas) EXPECT_NEAR(omega, expected, 1e-9 * expected) << at;
    EXPECT_NEAR(motor["closed_form_omega_rad_s"].get<double>(), expected, 1e-12 * expected);
    EXPECT_TRUE(motor["single_frequency_nonzero"].get<bool>());
    EXPECT_EQ(motor["xi_coordinates"], nlohmann::json::array({"q:joint1", "q:joint2", "theta:joint1", "theta:joint2"}));
    // the rigid modes first, at exactly zero
    EXPECT_TRUE(motor["modes"][0]["zero"].get<bool>());
    EXPECT_EQ(motor["modes"][0]["omega_rad_s"].get<double>(), 0);
  }
  // the table: the link-side output as without the flag, then the motor section
  const test::CliResult plain = test::RunCli(kScaled + "--at 0,0");
  const test::CliResult text = test::RunCli(kScaled + "--at 0,0 --motor-inertia scaled:0.5");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_EQ(text.output.compare(0, plain.output.size(), plain.output), 0) << text.output;
  EXPECT_NE(text.output.find("zero (rigid) modes: 2 of 4"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("non-zero modes single frequency: yes"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("every non-zero ω = √(λ(1 + 1/β)) = 12.247449 rad/s"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("  zero (rigid)\n"), std::string::npos) << text.output;
}

// B = diag(0.01, 0.01) kg·m² is not a multiple of M, so the reduced inertia μ = (M⁻¹ + B⁻¹)⁻¹ is
// not either: two frequencies, the eigenvalues of (M⁻¹ + B⁻¹)·K (motor_modes.h), computed here
// from Table 1's M at q = 0.
TEST(ModesMotor, ADiagonalMotorInertiaSplitsTheFrequency) {
  const test::CliResult r = test::RunCli(kScaled + "--at 0,0 --motor-inertia 0.01,0.01 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json motor = Json(r)["motor_modes"];
  EXPECT_EQ(motor["zero_modes"].get<int>(), 2);
  EXPECT_TRUE(motor["closed_form_omega_rad_s"].is_null());
  EXPECT_FALSE(motor["single_frequency_nonzero"].get<bool>());
  EXPECT_GT(motor["freq_spread_nonzero"].get<double>(), 0.1);
  const std::vector<double> omegas = NonZeroOmegas(motor);
  ASSERT_EQ(omegas.size(), 2u);

  Eigen::Matrix2d M;
  M << 1.43546, 0.44802, 0.44802, 0.18214;  // kg·m², Table 1 at q = 0 (modes_joints_test.cc)
  const Eigen::Matrix2d B = Eigen::Vector2d(0.01, 0.01).asDiagonal();
  const Eigen::EigenSolver<Eigen::Matrix2d> deflection((M.inverse() + B.inverse()) * 50 * M, false);
  std::vector<double> expected = {deflection.eigenvalues()[0].real(), deflection.eigenvalues()[1].real()};
  std::sort(expected.begin(), expected.end());
  for (int i = 0; i < 2; ++i) {
    // M printed to 5 digits: agreement to 1e-4 relative, against a split of tens of percent
    EXPECT_NEAR(omegas[i], std::sqrt(expected[i]), 1e-4 * std::sqrt(expected[i])) << i;
  }
  // a uniform b is the same B
  const nlohmann::json uniform = Json(test::RunCli(kScaled + "--at 0,0 --motor-inertia 0.01 --json"))["motor_modes"];
  EXPECT_EQ(uniform["modes"], motor["modes"]);
}

// Gravity acts on the links: the rigid motion swings under it and no mode is zero.
TEST(ModesMotor, GravityOnTheLinksLeavesNoZeroMode) {
  const test::CliResult r = test::RunCli(kScaled + "--at 0,0 --gravity --motor-inertia scaled:0.5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json motor = Json(r)["motor_modes"];
  EXPECT_EQ(motor["zero_modes"].get<int>(), 0);
  EXPECT_TRUE(motor["closed_form_omega_rad_s"].is_null());  // G breaks K = λ·M's closed form
  for (const auto& mode : motor["modes"]) EXPECT_GT(mode["omega_rad_s"].get<double>(), 0.5);
}

TEST(ModesMotor, BadMotorInertiasExitTwoNamingTheFlag) {
  const std::string base = kScaled + "--at 0,0 ";
  const std::pair<const char*, const char*> cases[] = {
      {"--motor-inertia=-0.1", "not positive definite (smallest eigenvalue -0.1)"},
      {"--motor-inertia 0.01,-0.02", "not positive definite (smallest eigenvalue -0.02)"},
      {"--motor-inertia 0", "not positive definite (smallest eigenvalue 0)"},
      {"--motor-inertia 0.01,0.01,0.01", "expected 1 value (every motor) or 2 (one per joint of the law: joint1, joint2), got 3"},
      {"--motor-inertia 0.01,", "no empty item"},
      {"--motor-inertia abc", "'abc' is not a number"},
      {"--motor-inertia nan", "not a finite number"},
      {"--motor-inertia ''", "expected a motor inertia"},
      {"--motor-inertia scaled:0", "expected one number β > 0"},
      {"--motor-inertia scaled:-1", "expected one number β > 0"},
      {"--motor-inertia scaled:", "--motor-inertia scaled:β"},
      {"--motor-inertia scaled:1,2", "expected one number β > 0"},
      {"--motor-inertia 0.1 --joints joint2", "not with --joints"},
  };
  for (const auto& [args, words] : cases) {
    const test::CliResult r = test::RunCli(base + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("--motor-inertia"), std::string::npos) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << args << "\n" << r.output;
  }
}

}  // namespace
}  // namespace xstiff
