// The corpus of malformed scenarios in tests/bad_scenarios/: every file fails with exit code 2,
// its documented message (file:line:column where it applies, key path, what was expected), and
// no output written. Generated cases cover what a file in the repository should not hold.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <vector>

#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// file stem → the message the CLI must print (a regex, after "error: <file>")
const std::map<std::string, std::string> kExpected = {
    {"alias_cycle_in_report", R"(:3:20: report.*: nested more than 6)"},
    {"alias_cycle_in_sequence", R"(:3:10: damping.*: nested more than 6)"},
    {"alias_cycle_in_variant", R"(:5:10: initial.*: nested more than 6)"},
    {"asymmetric_matrix", R"(:2:12: stiffness: stiffness matrix K is not symmetric)"},
    {"duration_too_many_steps", R"(:4:11: duration: duration / timestep exceeds 200000000 steps)"},
    {"initial_qd_above_mujoco_limit", R"(:6:8: initial\.qd: \|value\| above 1e10 \(MuJoCo's mjMAXVAL\): MuJoCo would reset the state to rest)"},
    {"initial_q_above_mujoco_limit_map", R"(:5:15: initial\.q\.joint2: \|value\| above 1e10)"},
    {"ocp_T_too_many_replay_steps", R"(:5:22: optimal_control\.T: T / timestep exceeds 200000000 replay steps)"},
    {"joints_unknown", R"(:4:18: joints: unknown joint 'elbow'; expected one of: joint1, joint2)"},
    {"joints_empty", R"(:4:9: joints: expected at least one name; leave the key out for the default)"},
    {"joints_duplicate", R"(:4:18: joints\[1\]: 'joint2' is named twice)"},
    {"joints_differ_from_stiffness", R"(:4:43: stiffness\.joints: the law's joints \(joint2\) differ from the scenario's joints \(joint1\); give the joints once, in `joints:`)"},
    {"joints_expect_on_joint_not_taking_part", R"(:6:3: expect\.fit:joint2: unknown metric; expected one of: fit:joint1, omega:joint1, still:joint1, fit_min)"},
    {"motors_free_on_throw", R"(:4:19: motors\.control: a throw drives its motors)"},
    {"motors_inertia_asymmetric", R"(:5:12: motors\.inertia: expected a symmetric matrix B)"},
    {"motors_inertia_indefinite", R"(:5:12: motors\.inertia: the motor inertia B must be positive definite .*smallest eigenvalue is -0\.1)"},
    {"motors_inertia_missing", R"(:3:9: motors: control: torque gives each motor a state .*set inertia)"},
    {"motors_inertia_negative", R"(:3:34: motors\.inertia: the motor inertia B must be positive definite)"},
    {"motors_joint_without_stiffness", R"(:3:47: motors\.joints: joint 'joint2' has no stiffness \(the law acts on joint1\))"},
    {"motors_kp_missing", R"(:3:9: motors: control: velocity_loop needs kp)"},
    {"motors_kp_zero", R"(:3:52: motors\.kp: expected K_P > 0)"},
    {"motors_loop_sweep_on_free_run", R"(:3:68: motors\.loop_sweep: .*only on a throw with control: velocity_loop)"},
    {"motors_loop_too_stiff", R"(:4:70: motors\.loop_sweep: the loop's pole max eig\(B⁻¹K_P\) = 1e\+15 1/s needs steps of)"},
    {"motors_no_springs", R"(:3:1: motors: the run has no springs \(stiffness\.law: none\))"},
    {"motors_on_virtual_run", R"(:5:1: motors: a virtual-coupling run has no joint springs)"},
    {"motors_unknown_key", R"(:3:39: motors\.gear: unknown key; expected one of: control, joints, inertia)"},
    {"damping_empty", R"(:3:10: damping: expected one value or one per joint \(2: joint1, joint2\), got 0)"},
    {"damping_negative", R"(:3:10: damping: expected damping >= 0)"},
    {"damping_wrong_count", R"(:3:10: damping: expected one value or one per joint \(2: joint1, joint2\), got 3)"},
    {"dup_expect_bound", R"(:4:23: expect\.fit_min\.min: key given twice in one mapping \(lines 4 and 4\); give it once)"},
    {"dup_flow", R"(:2:34: stiffness\.k: key given twice in one mapping \(lines 2 and 2\); give it once)"},
    {"dup_in_list_item", R"(:6:56: interactions\[0\]\.push\.start: key given twice in one mapping \(lines 6 and 6\); give it once)"},
    {"dup_in_variant_body", R"(:4:20: variants\.a\.duration: key given twice in one mapping \(lines 4 and 4\); give it once)"},
    {"dup_initial_q_map", R"(:4:20: initial\.q\.joint1: key given twice in one mapping \(lines 4 and 4\); give it once)"},
    {"dup_name", R"(:4:1: name: key given twice in one mapping \(lines 1 and 4\); give it once)"},
    {"dup_nested_block", R"(:5:3: initial\.q: key given twice in one mapping \(lines 4 and 5\); give it once)"},
    {"dup_record_key", R"(:4:10: record\.rate: key given twice in one mapping \(lines 3 and 4\); give it once)"},
    {"dup_report_key", R"(:5:3: report\.title: key given twice in one mapping \(lines 4 and 5\); give it once)"},
    {"dup_sweep_axes", R"(:5:3: sweep\.duration: key given twice in one mapping \(lines 4 and 5\); give it once)"},
    {"dup_sweep_long_form", R"(:7:5: sweep\.T\.values: key given twice in one mapping \(lines 5 and 7\); give it once)"},
    {"dup_top_level", R"(:4:1: duration: key given twice in one mapping \(lines 3 and 4\); give it once)"},
    {"dup_top_model", R"(:3:1: model: key given twice in one mapping \(lines 1 and 3\); give it once)"},
    {"dup_variant_names", R"(:5:3: variants\.a: key given twice in one mapping \(lines 4 and 5\); give it once)"},
    {"empty_file", R"(: the scenario file is empty)"},
    {"expect_min_gt_max", R"(:3:19: expect\.fit_min: min is greater than max)"},
    {"expect_no_bounds", R"(:3:19: expect\.fit_min: expected min, max or both)"},
    {"expect_unknown_metric", R"(:3:10: expect\.wobble: unknown metric; expected one of: fit:joint1)"},
    {"gravity_aware_configuration", R"(:2:12: stiffness: gravity_aware: only for mode fixed)"},
    {"gravity_aware_not_allowed", R"(:2:12: stiffness: stiffness matrix K is not positive definite .*allow_indefinite)"},
    {"guide_site_empty", R"(:6:19: interactions\[0\]\.guide\.site: expected a name, got an empty string)"},
    {"guide_starts_after_end", R"(:9:14: interactions\[0\]\.guide\.start: starts at t = 2 s, at or after the end of the run \(duration 1 s\))"},
    {"hold_after_end", R"(:7:36: interactions\[0\]\.hold\.trigger: starts at t = 3 s, at or after the end of the run \(duration 1 s\))"},
    {"hold_event_after_end", R"(:9:46: interactions\[0\]\.hold\.trigger: starts at t = 1 s, at or after the end of the run \(duration 1 s\))"},
    {"indefinite_matrix", R"(:2:12: stiffness: stiffness matrix K is not positive definite \(smallest eigenvalue -10)"},
    {"inf_value", R"(:3:11: duration: expected a finite number, got '\.inf')"},
    {"k_wrong_count", R"(:2:12: stiffness: k: expected one value or one per joint \(2\), got 3)"},
    {"key_of_other_law", R"(:2:35: stiffness\.lambda: unknown key; expected one of: law, joints, q_ref, allow_indefinite, k)"},
    {"lambda_zero", R"(:2:42: stiffness\.lambda: expected a positive number, got 0)"},
    {"matrix_rows_too_few", R"(:4:6: stiffness\.K: expected 2 rows \(one per joint: joint1, joint2\), got 1)"},
    {"matrix_rows_too_many", R"(:4:6: stiffness\.K: expected 2 rows \(one per joint: joint1, joint2\), got 5)"},
    {"matrix_wrong_size", R"(:2:29: stiffness\.K: expected 2 rows \(one per joint: joint1, joint2\), got 3)"},
    {"metrics_skip_too_long", R"(:4:17: metrics\.skip: must be shorter than the duration)"},
    {"missing_k", R"(:2:12: stiffness\.k: missing required key for law diagonal)"},
    {"missing_lambda", R"(:2:12: stiffness\.lambda: missing required key for law scaled_inertia)"},
    {"missing_law", R"(:2:12: stiffness\.law: missing required key; expected none \| diagonal)"},
    {"missing_matrix", R"(:2:12: stiffness\.K: missing required key for law matrix)"},
    {"missing_model", R"(: model: missing required key: the MJCF model file)"},
    {"missing_stiffness", R"(: stiffness: missing required key \(use law: none for no spring\))"},
    // a throw with torque-controlled motors (Eq. 8-9): its torque limit, required there only
    {"motors_torque_limit_free_run", R"(:4:55: motors\.torque_limit: torque_limit bounds the optimised τ of a throw with control: torque; a free run's torque is its profile)"},
    {"motors_torque_limit_zero", R"(:4:55: motors\.torque_limit: expected a torque limit > 0 \(N·m\): \|τ_i\| ≤ torque_limit_i, got 0)"},
    {"motors_torque_throw_without_limit", R"(:4:19: motors\.control: a throw with torque-controlled motors optimises τ within \|τ_i\| ≤ torque_limit_i: set torque_limit)"},
    {"model_bad_inertia", R"(:1:8: model: MuJoCo rejected model .*bad_inertia\.xml: Error: inertia must satisfy A \+ B >= C)"},
    {"model_is_directory", R"(:1:8: model: .*models: the model file is a directory; expected a regular file)"},
    {"model_massless_geoms", R"(:1:8: model: MuJoCo rejected model .*massless_geoms\.xml: Error: mass and inertia of moving bodies must be larger than mjMINVAL\nObject name = link1, id = 1, line = 3)"},
    {"model_negative_mass", R"(:1:8: model: MuJoCo rejected model .*negative_mass\.xml: Error: mass and inertia of moving bodies must be larger than mjMINVAL\nObject name = link1, id = 1, line = 3)"},
    {"model_rejected_by_mujoco", R"(:1:8: model: MuJoCo rejected model .*broken\.xml: XML Error: Schema violation)"},
    {"model_without_sites", R"(: record\.site: unknown site 'ee'; the model's sites are: \(none\))"},
    {"model_zero_inertia", R"(:1:8: model: MuJoCo rejected model .*zero_inertia\.xml: Error: mass and inertia of moving bodies must be larger than mjMINVAL\nObject name = link1, id = 1, line = 3)"},
    {"model_zero_mass", R"(:1:8: model: MuJoCo rejected model .*zero_mass\.xml: Error: mass and inertia of moving bodies)"},
    {"name_dot", R"(:1:7: name: expected letters, digits, '_', '-' or '\.', not dots alone \(it names the output folder\))"},
    {"name_dotdot", R"(:1:7: name: expected letters, digits, '_', '-' or '\.', not dots alone \(it names the output folder\))"},
    {"name_dots", R"(:1:7: name: expected letters, digits, '_', '-' or '\.', not dots alone \(it names the output folder\))"},
    {"name_empty", R"(:1:7: name: expected letters, digits, '_', '-' or '\.', not dots alone \(it names the output folder\))"},
    {"name_null", R"(:1:1: name: expected a string)"},
    {"name_with_slash", R"(:1:7: name: expected letters, digits)"},
    {"nan_value", R"(:3:11: duration: expected a finite number, got '\.nan')"},
    {"negative_duration", R"(:3:11: duration: expected a positive number, got -1)"},
    {"non_pd_diagonal", R"(:2:12: stiffness: stiffness matrix K is not positive definite \(smallest eigenvalue -1 )"},
    {"null_duration", R"(:3:1: duration: expected a number)"},
    {"null_in_flow", R"(:3:11: initial\.q: expected a list of values or a map of joint names to values)"},
    {"null_integrator", R"(:3:1: integrator: expected a string)"},
    {"null_model", R"(:1:1: model: expected a string)"},
    {"null_nested", R"(:4:3: record\.rate: expected a number)"},
    {"only_comment", R"(: the scenario file is empty)"},
    {"out_of_range_number", R"(:3:11: duration: expected a number, got '1e400')"},
    {"push_body_empty", R"(:6:18: interactions\[0\]\.push\.body: expected a name, got an empty string)"},
    {"push_site_empty", R"(:6:18: interactions\[0\]\.push\.site: expected a name, got an empty string)"},
    {"push_starts_after_end", R"(:7:51: interactions\[0\]\.push\.start: starts at t = 1\.5 s, at or after the end of the run \(duration 1 s\))"},
    {"push_starts_at_end", R"(:7:51: interactions\[0\]\.push\.start: starts at t = 1 s, at or after the end of the run \(duration 1 s\))"},
    {"q_ref_wrong_count", R"(:2:41: stiffness\.q_ref: expected 2 values \(joint1, joint2\), got 1)"},
    {"record_interval_longer_in_variant", R"(:7:20: record\.rate \(variant short\): the sampling interval 1/rate = 1 s is longer than the run \(duration 0\.5 s\))"},
    {"record_interval_longer_than_run", R"(:4:16: record\.rate: the sampling interval 1/rate = 1 s is longer than the run \(duration 0\.5 s\); nothing after )"},
    {"record_rate_not_multiple", R"(:3:16: record\.rate: the sampling interval 1/rate = 0\.00333333 s must be a whole number of timesteps)"},
    {"record_site_empty", R"(:3:16: record\.site: expected a name, got an empty string)"},
    {"readme_unknown_run", R"(:4:36: report\.readme\.numbers: unknown run 'couple'; expected one of: default)"},
    {"readme_unknown_metric", R"(:4:36: report\.readme\.numbers: unknown metric 'ee_speed_final' for run default; expected one of: fit:joint1)"},
    {"readme_holds_without_sweep", R"(:7:36: report\.readme\.numbers: \{holds N\} and \{upto N\} count grid points: this file has no sweep)"},
    {"readme_bad_placeholder", R"(:4:36: report\.readme\.numbers: \{freq_spread\}: expected \{RUN\.METRIC\})"},
    {"report_check_without_bound", R"(:6:16: report\.claims\[0\]\.checks\[0\]: a check needs min, max, below or above)"},
    {"report_claim_metric_of_other_kind", R"(:7:38: report\.claims\[0\]\.checks\[0\]\.metric: unknown metric 'ee_speed_final' for run default; expected one of: fi)"},
    {"report_claim_unknown_metric", R"(:6:43: report\.claims\[0\]\.checks\[0\]\.metric: unknown metric 'wobble' for run default; expected one of: fit:joint1)"},
    {"report_figure_unknown_layout", R"(:4:22: report\.figures\[0\]\.layout: expected one of phase_plots \| joint_phases \| energy_transfer \| throw \| slingshot \| variable_stiffness, got 'bars')"},
    {"report_figure_width_unknown", R"(:4:17: report\.figure_width: expected one of column \| text, got 'page')"},
    {"report_metric_of_other_joint", R"(:4:13: report\.metrics\[0\]: unknown metric 'omega:joint3'; expected one of: fit:joint1, fit:joint2, omega:joint1)"},
    {"report_sweep_claim_unknown_metric", R"(:8:43: report\.claims\[0\]\.checks\[0\]\.metric: unknown metric 'fit_mean' for run duration=1; expected one of: fit:j)"},
    {"report_unknown_metric", R"(:4:22: report\.metrics\[1\]: unknown metric 'wobble'; expected one of: fit:joint1, fit:joint2, omega:joint1, omeg)"},
    {"report_unknown_variant", R"(:6:26: report\.claims\[0\]\.checks\[0\]\.variant: unknown variant 'ghost')"},
    {"resolved_variant_dot", R"(:2:10: variant: expected letters, digits, '_', '-', '\.', '\+' or '=', not dots alone \(it names the output folde)"},
    {"resolved_variant_dotdot", R"(:2:10: variant: expected letters, digits, '_', '-', '\.', '\+' or '=', not dots alone \(it names the output folde)"},
    {"robot_on_model_without_robot_data", R"(:6:3: robot: not given, and the model has no <custom> numerics for them \(franka_joint_impedance, franka_velocity_limit, franka_acceleration_limit, franka_jerk_limit, franka_torque_limit\): set stiffness, velocity_limit, acceleration_limit, jerk_limit, torque_limit under robot:)"},
    {"robot_partly_given_on_model_without_robot_data", R"(:6:3: robot: not given, and the model has no <custom> numerics for them \(franka_acceleration_limit, franka_jerk_limit, franka_torque_limit\): set acceleration_limit, jerk_limit, torque_limit under robot: \(one value, or one per joint: 2\))"},
    {"robot_stiffness_empty", R"(:5:20: robot\.stiffness: expected one value or one per joint, got an empty list)"},
    {"robot_torque_limit_empty", R"(:6:17: robot\.torque_limit: expected one value or one per joint, got an empty list)"},
    {"robot_velocity_limit_empty", R"(:6:19: robot\.velocity_limit: expected one value or one per joint, got an empty list)"},
    {"second_document", R"(:3:1: a second YAML document; a scenario file holds one \(remove the '---' and what follows, or use variants:\))"},
    {"second_document_after_end", R"(:3:1: a second YAML document; a scenario file holds one \(remove the '---' and what follows, or use variants:\))"},
    {"second_document_after_start", R"(:4:1: a second YAML document; a scenario file holds one \(remove the '---' and what follows, or use variants:\))"},
    {"second_document_empty", R"(:3:1: a second YAML document; a scenario file holds one \(remove the '---' and what follows, or use variants:\))"},
    {"stiffness_joints_duplicate", R"(:2:52: stiffness\.joints\[1\]: 'joint1' is named twice)"},
    {"stiffness_joints_empty", R"(:2:43: stiffness\.joints: expected at least one name; leave the key out for the default)"},
    {"stiffness_joints_empty_name", R"(:2:44: stiffness\.joints\[0\]: expected a name, got an empty string)"},
    {"sweep_grid_too_many", R"(:5:3: sweep: the grid expands to more than 10000 runs; split it over several files \(and --shard\))"},
    {"sweep_value_bad", R"(:6:7: duration \(variant duration=-1\): expected a positive number, got -1)"},
    {"sweep_value_nested_bad", R"(:4:21: stiffness \(variant k=-5\): stiffness matrix K is not positive definite \(smallest eigenvalue -5 N·m/rad\);)"},
    {"sweep_value_wrong_type", R"(:5:17: duration \(variant T=b\): expected a number)"},
    {"syntax_bad_indent", R"(:4:2: YAML syntax error: end of map not found)"},
    {"syntax_tab_indent", R"(:3:3: YAML syntax error)"},
    {"syntax_unclosed_bracket", R"(:3:1: YAML syntax error: end of sequence flow not found)"},
    {"timestep_longer_than_duration", R"(:4:11: timestep: timestep is longer than the duration)"},
    {"too_many_steps", R"(:4:11: timestep: duration / timestep exceeds 200000000 steps)"},
    {"top_level_list", R"(:1:1: expected a mapping of keys to values)"},
    {"render_panels_unknown", R"(:4:27: render\.panels: unknown joint 'elbow'; expected one of: joint1, joint2)"},
    {"render_panels_empty", R"(:4:18: render\.panels: expected at least one name; leave the key out for the default)"},
    {"render_panels_duplicate", R"(:4:27: render\.panels\[1\]: 'joint2' is named twice)"},
    {"render_panels_not_a_list", R"(:4:18: render\.panels: expected a list of names)"},
    {"render_panels_while_off", R"(:4:39: render\.panels: the panels are off \(phase_panels: false\); give one of the two keys)"},
    {"trace_site_empty", R"(:3:22: render\.trace_site: expected a name, got an empty string)"},
    {"two_run_kinds", R"(:4:1: virtual: a scenario runs one kind of run: optimal_control \(a throw\) or virtual \(the coupled robot\), not both)"},
    {"unknown_integrator", R"(:3:13: integrator: expected one of RK4 \| Euler \| implicit, got 'leapfrog')"},
    {"unknown_joint_initial", R"(:3:15: initial\.q\.elbow: unknown joint; expected one of: joint1, joint2)"},
    {"unknown_joint_stiffness", R"(:2:51: stiffness\.joints: unknown joint 'wrist')"},
    {"unknown_law", R"(:2:18: stiffness\.law: unknown law 'springy')"},
    {"unknown_mode", R"(:2:51: stiffness\.mode: expected one of fixed \| configuration, got 'sometimes')"},
    {"unknown_nested_key", R"(:3:22: initial\.qdd: unknown key; expected one of: q, qd)"},
    {"unknown_push_site", R"(:5:18: interactions\[0\]\.push\.site: unknown site 'hand'; the model's sites are: ee)"},
    {"unknown_site", R"(:3:16: record\.site: unknown site 'hand'; the model's sites are: ee)"},
    {"vsa_kind_not_the_law", R"(:5:15: optimal_control\.vsa\.kind: the scenario's K is not of the uncoupled_common form)"},
    {"vsa_min_above_max", R"(:5:38: optimal_control\.vsa\.max: must be at least vsa\.min)"},
    {"vsa_min_zero", R"(:5:29: optimal_control\.vsa\.min: must be positive: K\(t\) must stay positive definite)"},
    {"vsa_stiffness_outside_range", R"(:5:8: optimal_control\.vsa: the scenario's stiffness \(50\) lies outside \[min, max\] = \[60, 100\])"},
    {"vsa_w_max_negative", R"(:5:50: optimal_control\.vsa\.w_max: must be zero or positive)"},
    {"refine_not_finer", R"(:5:11: optimal_control\.refine: must be more intervals than N = 50)"},
    {"ocp_scaling_unknown", R"(:5:12: optimal_control\.scaling: .*none \| bounds)"},
    {"vsa_with_torque_motors", R"(:3:19: motors\.control: optimal_control\.vsa is optimised with ideal motors: control ideal, or velocity_loop)"},
    {"vsa_without_throw", R"(:3:1: vsa: unknown key; expected one of: name, variants)"},
    {"unknown_top_key", R"(:3:1: colour: unknown key; expected one of: name, variants)"},
    {"unknown_trace_site", R"(:3:22: render\.trace_site: unknown site 'tip'; the model's sites are: ee)"},
    {"variant_bad_name", R"(:4:3: variants\.two words: expected letters, digits)"},
    {"variant_bad_stiffness_key", R"(:5:16: stiffness \(variant a\): stiffness matrix K is not positive definite \(smallest eigenvalue -1 N·m/rad\); se)"},
    {"variant_bad_value", R"(:5:15: duration \(variant a\): expected a positive number, got -1)"},
    {"variant_damping_empty", R"(:5:14: damping \(variant a\): expected one value or one per joint \(2: joint1, joint2\), got 0)"},
    {"variant_damping_wrong_count", R"(:6:14: damping \(variant b\): expected one value or one per joint \(2: joint1, joint2\), got 3)"},
    {"variant_dot", R"(:4:3: variants\.\.: expected letters, digits, '_', '-' or '\.', not dots alone \(it names the output folder\))"},
    {"variant_dotdot", R"(:4:3: variants\.\.\.: expected letters, digits, '_', '-' or '\.', not dots alone \(it names the output folder\))"},
    {"variant_dots", R"(:5:3: variants\.\.\.\.: expected letters, digits, '_', '-' or '\.', not dots alone \(it names the output folder\))"},
    {"variant_empty_name", R"(:4:3: variants\.: expected letters, digits, '_', '-' or '\.', not dots alone \(it names the output folder\))"},
    {"variant_null_value", R"(:5:5: duration \(variant a\): expected a number)"},
    {"variant_unknown_key", R"(:4:7: variants\.a\.stifness: unknown key)"},
    {"variant_unknown_nested_key", R"(:5:15: initial \(variant a\)\.qdd: unknown key; expected one of: q, qd)"},
    {"variants_empty", R"(:3:11: variants: expected at least one variant)"},
    {"variants_times_sweep_too_many", R"(:16:3: sweep: the grid expands to more than 10000 runs; split it over several files \(and --shard\))"},
    {"virtual_joints_duplicate", R"(:4:60: stiffness\.joints\[2\]: 'joint2' is named twice)"},
    {"virtual_without_robot_data", R"(:4:1: robot: not given, and the model has no <custom> numerics for them \(franka_joint_impedance, franka_velocity_limit, franka_acceleration_limit, franka_jerk_limit, franka_torque_limit\))"},
    {"wrong_length_initial_q", R"(:3:14: initial\.q: expected 2 values \(joint1, joint2\), got 3)"},
    {"wrong_type_duration_list", R"(:3:11: duration: expected a number)"},
    {"wrong_type_duration_string", R"(:3:11: duration: expected a number, got 'ten')"},
    {"wrong_type_gravity", R"(:3:10: gravity: expected true or false)"},
    {"wrong_type_initial", R"(:3:10: initial: expected a mapping of keys to values)"},
    {"wrong_type_q_entry", R"(:3:18: initial\.q\[1\]: expected a number)"},
    {"zero_timestep", R"(:3:11: timestep: expected a positive number, got 0)"},
};

struct CliResult {
  int exit_code = -1;
  std::string output;
};

// test::RunCli under `timeout`: a case that hangs fails (exit 137) instead of holding the suite.
CliResult RunGuarded(const std::string& args) {
  const std::string command = "timeout -s KILL 20 " + std::string(XSTIFF_CLI) + " " + args + " 2>&1";
  CliResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

void ExpectRejected(const fs::path& file, const std::string& message, const fs::path& out) {
  const CliResult r = RunGuarded("run " + file.string() + " --out " + out.string());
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
  EXPECT_GE(files, 140u);
}

// Cases a file in the repository should not hold (bytes that are not text, bombs, megabytes),
// written at test time: (file name, bytes, the message after "error: <file>").
struct GeneratedCase {
  std::string name, bytes, message;
};

std::string Repeat(const std::string& text, size_t n) {
  std::string out;
  out.reserve(text.size() * n);
  for (size_t i = 0; i < n; ++i) out += text;
  return out;
}

std::vector<GeneratedCase> GeneratedCases() {
  const std::string model = test::SourcePath("models/double_pendulum.xml");
  const std::string head = "model: " + model + "\nstiffness: {law: none}\n";  // two lines
  std::vector<GeneratedCase> cases = {
      // NUL bytes: yaml-cpp would end the text there, and a path would be cut short
      {"nul_in_value", head + std::string("description: a\0b\n", 17), R"(:3:15: a NUL byte; a scenario is UTF-8 text)"},
      {"nul_at_start", std::string("\0", 1) + head, R"(:1:1: a NUL byte)"},
      {"nul_in_model_path", "model: " + model + std::string("\0.txt\n", 6) + "stiffness: {law: none}\n",
       ":1:" + std::to_string(8 + model.size()) + ": a NUL byte"},
      // bytes that are not UTF-8
      {"utf8_lone_continuation", head + "description: \x80\n", R"(:3:14: byte 0x80 is not UTF-8)"},
      {"utf8_overlong", head + "description: \xC0\xAF\n", R"(:3:14: byte 0xC0 is not UTF-8)"},
      {"utf8_surrogate", head + "description: \xED\xA0\x80\n", R"(:3:14: byte 0xED is not UTF-8)"},
      {"utf8_truncated", head + "description: \xE2\x82\n", R"(:3:14: byte 0xE2 is not UTF-8)"},
      {"utf8_truncated_at_end", head + "description: x\xE2", R"(:3:15: byte 0xE2 is not UTF-8)"},
      {"utf8_beyond_unicode", head + "description: \xF4\x90\x80\x80\n", R"(:3:14: byte 0xF4 is not UTF-8)"},
      {"utf8_byte_ff", head + "description: \xFF\xFE\n", R"(:3:14: byte 0xFF is not UTF-8)"},
      {"latin1_description", head + "description: caf\xE9\n", R"(:3:17: byte 0xE9 is not UTF-8 \(Latin-1 or binary\?\))"},
      {"latin1_name", "name: r\xE9sum\xE9\n" + head, R"(:1:8: byte 0xE9 is not UTF-8)"},
      {"latin1_key", head + "\xE9t\xE9: 1\n", R"(:3:1: byte 0xE9 is not UTF-8)"},
      // size
      {"just_over_1mib", head + "description: \"" + std::string((1 << 20) + 1 - head.size() - 16, 'x') + "\"\n",
       R"(: the scenario file is 1048577 bytes; the limit is 1 MiB)"},
  };

  // a billion laughs: nine anchors, each a list of ten aliases of the one before (10^9 nodes)
  std::string laughs = head + "metrics:\n  skip:\n    - &a0 [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n";
  for (int i = 1; i < 9; ++i) {
    const std::string alias = "*a" + std::to_string(i - 1);
    laughs += "    - &a" + std::to_string(i) + " [" + Repeat(alias + ", ", 9) + alias + "]\n";
  }
  laughs += "variants:\n  v: {metrics: {skip: *a8}}\n";
  cases.push_back({"billion_laughs", laughs, R"(:\d+:\d+: metrics\.skip\[\d+\].*: the document expands to more than 1000000 nodes through its aliases)"});
  // 150,000 aliased matrix rows for a two-joint model
  cases.push_back({"aliased_rows_150000", "model: " + model + "\nstiffness:\n  law: matrix\n  K: [&r [10, 0], " +
                                               Repeat("*r, ", 149998) + "*r]\n",
                   R"(:4:6: stiffness\.K: a list of 150000 entries; the limit is 10000)"});
  cases.push_back({"list_10001", head + "damping: [" + Repeat("0, ", 10000) + "0]\n",
                   R"(:3:10: damping: a list of 10001 entries; the limit is 10000)"});
  // 20,000 variants: refused before any is merged or parsed
  std::string many = head + "variants:\n";
  for (int i = 0; i < 20000; ++i) many += "  v" + std::to_string(i) + ": {}\n";
  cases.push_back({"variants_20000", many, R"(:3:1: variants: 20000 variants; a file runs at most 10000)"});

  // every top-level key given twice: the error names both lines
  const std::vector<std::pair<std::string, std::string>> keys = {
      {"model", model},        {"stiffness", "{law: none}"}, {"name", "x"},          {"description", "x"},
      {"duration", "1"},       {"timestep", "0.001"},        {"integrator", "RK4"},  {"gravity", "true"},
      {"cancel_bias", "false"}, {"damping", "0"},            {"initial", "{}"},      {"record", "{}"},
      {"metrics", "{}"},       {"expect", "{}"},             {"render", "{}"},       {"divergence", "{}"},
      {"report", "{}"},        {"variants", "{a: {}}"},      {"sweep", "{duration: [1]}"},
      {"joints", "[joint1]"},  {"model_actuators", "off"}};
  for (const auto& [key, value] : keys) {
    std::string text;
    if (key != "model") text += "model: " + model + "\n";
    if (key != "stiffness") text += "stiffness: {law: none}\n";
    const int line = key == "model" || key == "stiffness" ? 2 : 3;  // the first of the two
    text += key + ": " + value + "\n" + key + ": " + value + "\n";
    cases.push_back({"dup_key_" + key, text,
                     ":" + std::to_string(line + 1) + ":1: " + key + ": key given twice in one mapping \\(lines " +
                         std::to_string(line) + " and " + std::to_string(line + 1) + "\\)"});
  }
  // names of dots alone would be the output folder itself or its parent
  for (const std::string dots : {".", "..", "...", "....."}) {
    cases.push_back({"name_of_dots_" + std::to_string(dots.size()), "name: '" + dots + "'\n" + head,
                     R"(:1:7: name: expected letters, digits, '_', '-' or '\.', not dots alone)"});
    cases.push_back({"variant_of_dots_" + std::to_string(dots.size()), head + "variants:\n  ok: {}\n  '" + dots + "': {}\n",
                     R"(:5:3: variants\.[.]+: expected letters, digits, '_', '-' or '\.', not dots alone)"});
  }
  return cases;
}

TEST(BadScenarios, GeneratedCasesAreRejected) {
  const fs::path dir = test::TempDir("bad_generated");
  size_t n = 0;
  for (const GeneratedCase& c : GeneratedCases()) {
    const fs::path file = dir / (c.name + ".yaml");
    std::ofstream(file, std::ios::binary) << c.bytes;
    ExpectRejected(file, c.message, dir / "out");
    ++n;
  }
  EXPECT_GE(n, 45u);
}

TEST(BadScenarios, GeneratedDeepNestingAndHugeFilesAreRejected) {
  const fs::path dir = test::TempDir("bad_generated_big");
  const std::string head = "model: " + test::SourcePath("models/double_pendulum.xml") + "\nstiffness: {law: none}\n";
  const int depth = 100000;
  test::WriteText(dir / "deep.yaml", head + "duration: " + std::string(depth, '[') + std::string(depth, ']') + "\n");
  ExpectRejected(dir / "deep.yaml", R"(:3:\d+: YAML syntax error: nested too deeply for the YAML parser)", dir / "out");
  test::WriteText(dir / "huge.yaml", head + "description: \"" + std::string(10 << 20, 'x') + "\"\n");
  ExpectRejected(dir / "huge.yaml", R"(: the scenario file is 10485\d+ bytes; the limit is 1 MiB)", dir / "out");
}

}  // namespace
}  // namespace xstiff
