// The corpus of malformed scenarios in tests/bad_scenarios/: every file fails with exit code 2,
// its documented message (file:line:column where it applies, key path, what was expected), and
// no output written. Generated cases cover what a file in the repository should not hold.
#include <gtest/gtest.h>

#include <map>
#include <regex>

#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// file stem → the message the CLI must print (a regex, after "error: <file>")
const std::map<std::string, std::string> kExpected = {
    {"alias_cycle_in_variant", R"(:5:10: variants\.v: nested more than 64 levels deep where merged over the base; does an alias \(\*name\) refer to its own anchor\?)"},
    {"asymmetric_matrix", R"(:2:12: stiffness: stiffness matrix K is not symmetric)"},
    {"damping_negative", R"(:3:10: damping: expected damping >= 0)"},
    {"empty_file", R"(: the scenario file is empty)"},
    {"expect_min_gt_max", R"(:3:19: expect\.fit_min: min is greater than max)"},
    {"expect_no_bounds", R"(:3:19: expect\.fit_min: expected min, max or both)"},
    {"expect_unknown_metric", R"(:3:10: expect\.wobble: unknown metric; expected one of: fit:joint1)"},
    {"gravity_aware_configuration", R"(:2:12: stiffness: gravity_aware: only for mode fixed)"},
    {"gravity_aware_not_allowed", R"(:2:12: stiffness: stiffness matrix K is not positive definite .*allow_indefinite)"},
    {"indefinite_matrix", R"(:2:12: stiffness: stiffness matrix K is not positive definite \(smallest eigenvalue -10)"},
    {"inf_value", R"(:3:11: duration: expected a finite number, got '\.inf')"},
    {"k_wrong_count", R"(:2:12: stiffness: k: expected one value or one per joint \(2\), got 3)"},
    {"key_of_other_law", R"(:2:35: stiffness\.lambda: unknown key; expected one of: law, joints, q_ref, allow_indefinite, k)"},
    {"lambda_zero", R"(:2:42: stiffness\.lambda: expected a positive number, got 0)"},
    {"matrix_wrong_size", R"(:2:12: stiffness: K: expected 2 rows, got 3)"},
    {"metrics_skip_too_long", R"(:4:17: metrics\.skip: must be shorter than the duration)"},
    {"missing_k", R"(:2:12: stiffness\.k: missing required key for law diagonal)"},
    {"missing_lambda", R"(:2:12: stiffness\.lambda: missing required key for law scaled_inertia)"},
    {"missing_law", R"(:2:12: stiffness\.law: missing required key; expected none \| diagonal)"},
    {"missing_matrix", R"(:2:12: stiffness\.K: missing required key for law matrix)"},
    {"missing_model", R"(: model: missing required key: the MJCF model file)"},
    {"missing_stiffness", R"(: stiffness: missing required key \(use law: none for no spring\))"},
    {"model_bad_inertia", R"(:1:8: model: MuJoCo rejected model .*bad_inertia\.xml: Error: inertia must satisfy A \+ B >= C)"},
    {"model_is_directory", R"(:1:8: model: .*models: the model file is a directory; expected a regular file)"},
    {"model_massless_geoms", R"(:1:8: model: MuJoCo rejected model .*massless_geoms\.xml: Error: mass and inertia of moving bodies must be larger than mjMINVAL\nObject name = link1, id = 1, line = 3)"},
    {"model_negative_mass", R"(:1:8: model: MuJoCo rejected model .*negative_mass\.xml: Error: mass and inertia of moving bodies must be larger than mjMINVAL\nObject name = link1, id = 1, line = 3)"},
    {"model_rejected_by_mujoco", R"(:1:8: model: MuJoCo rejected model .*broken\.xml: XML Error: Schema violation)"},
    {"model_without_sites", R"(: record\.site: unknown site 'ee'; the model's sites are: \(none\))"},
    {"model_zero_inertia", R"(:1:8: model: MuJoCo rejected model .*zero_inertia\.xml: Error: mass and inertia of moving bodies must be larger than mjMINVAL\nObject name = link1, id = 1, line = 3)"},
    {"model_zero_mass", R"(:1:8: model: MuJoCo rejected model .*zero_mass\.xml: Error: mass and inertia of moving bodies)"},
    {"name_with_slash", R"(:1:7: name: expected letters, digits)"},
    {"nan_value", R"(:3:11: duration: expected a finite number, got '\.nan')"},
    {"negative_duration", R"(:3:11: duration: expected a positive number, got -1)"},
    {"non_pd_diagonal", R"(:2:12: stiffness: stiffness matrix K is not positive definite \(smallest eigenvalue -1 )"},
    {"only_comment", R"(: the scenario file is empty)"},
    {"out_of_range_number", R"(:3:11: duration: expected a number, got '1e400')"},
    {"q_ref_wrong_count", R"(:2:41: stiffness\.q_ref: expected 2 values \(joint1, joint2\), got 1)"},
    {"record_rate_not_multiple", R"(:3:16: record\.rate: the sampling interval 1/rate = 0\.00333333 s must be a whole number of timesteps)"},
    {"report_check_without_bound", R"(:6:16: report\.claims\[0\]\.checks\[0\]: a check needs min, max, below or above)"},
    {"report_unknown_variant", R"(:6:26: report\.claims\[0\]\.checks\[0\]\.variant: unknown variant 'ghost')"},
    {"syntax_bad_indent", R"(:4:2: YAML syntax error: end of map not found)"},
    {"syntax_tab_indent", R"(:3:3: YAML syntax error)"},
    {"syntax_unclosed_bracket", R"(:3:1: YAML syntax error: end of sequence flow not found)"},
    {"timestep_longer_than_duration", R"(:4:11: timestep: timestep is longer than the duration)"},
    {"too_many_steps", R"(:4:11: timestep: duration / timestep exceeds 200000000 steps)"},
    {"top_level_list", R"(:1:1: expected a mapping of keys to values)"},
    {"two_run_kinds", R"(:4:1: virtual: a scenario runs one kind of run: optimal_control \(a throw\) or virtual \(the coupled robot\), not both)"},
    {"unknown_integrator", R"(:3:13: integrator: expected one of RK4 \| Euler \| implicit, got 'leapfrog')"},
    {"unknown_joint_initial", R"(:3:15: initial\.q\.elbow: unknown joint; expected one of: joint1, joint2)"},
    {"unknown_joint_stiffness", R"(:2:51: stiffness\.joints: unknown joint 'wrist')"},
    {"unknown_law", R"(:2:18: stiffness\.law: unknown law 'springy')"},
    {"unknown_mode", R"(:2:51: stiffness\.mode: expected one of fixed \| configuration, got 'sometimes')"},
    {"unknown_nested_key", R"(:3:22: initial\.qdd: unknown key; expected one of: q, qd)"},
    {"unknown_push_site", R"(:5:18: interactions\[0\]\.push\.site: unknown site 'hand'; the model's sites are: ee)"},
    {"unknown_site", R"(:3:16: record\.site: unknown site 'hand'; the model's sites are: ee)"},
    {"unknown_top_key", R"(:3:1: colour: unknown key; expected one of: name, variants)"},
    {"unknown_trace_site", R"(:3:22: render\.trace_site: unknown site 'tip'; the model's sites are: ee)"},
    {"variant_bad_name", R"(:4:3: variants\.two words: expected letters, digits)"},
    {"variant_unknown_key", R"(:4:7: variants\.a\.stifness: unknown key)"},
    {"variants_empty", R"(:3:11: variants: expected at least one variant)"},
    {"wrong_length_initial_q", R"(:3:14: initial\.q: expected 2 values \(joint1, joint2\), got 3)"},
    {"wrong_type_duration_list", R"(:3:11: duration: expected a number)"},
    {"wrong_type_duration_string", R"(:3:11: duration: expected a number, got 'ten')"},
    {"wrong_type_gravity", R"(:3:10: gravity: expected true or false)"},
    {"wrong_type_initial", R"(:3:10: initial: expected a mapping of keys to values)"},
    {"wrong_type_q_entry", R"(:3:18: initial\.q\[1\]: expected a number)"},
    {"zero_timestep", R"(:3:11: timestep: expected a positive number, got 0)"},
};

void ExpectRejected(const fs::path& file, const std::string& message, const fs::path& out) {
  const test::CliResult r = test::RunCli("run " + file.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << file << "\n" << r.output;
  const std::string pattern = "error: " + std::regex_replace(file.string(), std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") + message;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(pattern))) << file << "\n" << r.output;
  EXPECT_FALSE(fs::exists(out)) << "output written for " << file;
}

TEST(BadScenarios, EveryFileInTheCorpusFailsWithItsDocumentedError) {
  const fs::path corpus = test::SourcePath("tests/bad_scenarios");
  const fs::path out = test::TempDir("bad_corpus") / "out";
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string stem = entry.path().stem().string();
    auto it = kExpected.find(stem);
    ASSERT_NE(it, kExpected.end()) << "no documented error for " << entry.path();
    // the CLI sees the path relative to the corpus folder, as a user typing it would
    const fs::path relative = fs::relative(entry.path(), fs::current_path());
    ExpectRejected(relative, it->second, out);
  }
  EXPECT_EQ(files, kExpected.size()) << "a documented case has no file";
  EXPECT_GE(files, 40u);
}

TEST(BadScenarios, GeneratedDeepNestingAndHugeFilesAreRejected) {
  const fs::path dir = test::TempDir("bad_generated");
  const std::string head = "model: " + test::SourcePath("models/double_pendulum.xml") + "\nstiffness: {law: none}\n";
  const int depth = 100000;
  test::WriteText(dir / "deep.yaml", head + "duration: " + std::string(depth, '[') + std::string(depth, ']') + "\n");
  ExpectRejected(dir / "deep.yaml", R"(:3:\d+: YAML syntax error: nested too deeply for the YAML parser)", dir / "out");
  test::WriteText(dir / "huge.yaml", head + "description: \"" + std::string(10 << 20, 'x') + "\"\n");
  ExpectRejected(dir / "huge.yaml", R"(: the scenario file is 10485\d+ bytes; the limit is 1 MiB)", dir / "out");
}

}  // namespace
}  // namespace xstiff
