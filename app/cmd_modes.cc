// xstiff modes MODEL --stiffness LAW ... --at q: the eigenmodes of Eq. (3) at a configuration.
// Every error names the model file and the flag that was wrong.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dynamics/modes.h"
#include "dynamics/rigid_body.h"
#include "commands.h"
#include "modes_motor.h"
#include "number_text.h"
#include "common/errors.h"
#include "common/input_file.h"
#include "common/join.h"
#include "model/model.h"
#include "stiffness/law_registry.h"
#include "stiffness/stiffness_builder.h"

namespace xstiff::cli {
namespace {

struct ModesOptions {
  std::string model, law = "scaled_inertia", mode = "fixed", at, k;
  std::string lambda;  // as written: checked by the field walk, which names --lambda
  std::string joints, others = "free";  // --joints (empty: every joint), --others free | held
  bool joints_given = false, others_given = false;
  bool mode_given = false, gravity = false, gravity_aware = false, json = false;
  std::string motor_inertia;  // --motor-inertia B (modes_motor.h); empty: the link side alone
  bool motor_inertia_given = false;
  std::vector<std::string> params;  // --param KEY=VALUE
};

// The law's parameters from the command line, by the same field walk every reader of
// parameters uses (stiffness/law_params.h VisitFields): `--param KEY=VALUE` for any field of
// any registered law, and --lambda, --k, --mode, --gravity-aware for the fields of those names.
// Numbers and flags as written ("50", "true"), per-joint values and matrices comma-separated
// ("50,20"; rows by ';': "10,2;2,5"), choices by name. Every given key must be the law's.
class FlagParams : public ParamVisitor {
 public:
  FlagParams(std::string law, std::map<std::string, std::string> given) : law_(std::move(law)), given_(std::move(given)) {}

  void Number(const char* key, double& value, const FieldInfo& info) override {
    const std::string* text = Take(key, info);
    if (!text) return;
    const std::vector<double> v = ParseList(*text, Flag(key));
    if (v.size() != 1) throw InputError(Flag(key) + ": expected one number, got '" + *text + "'");
    if (info.positive && !(v[0] > 0)) throw InputError(Flag(key) + ": expected a number > 0 (" + info.unit + "), got '" + *text + "'");
    value = v[0];
  }
  void Flag(const char* key, bool& value, const FieldInfo& info) override {
    const std::string* text = Take(key, info);
    if (!text) return;
    if (*text != "true" && *text != "false") throw InputError(Flag(key) + ": expected true or false, got '" + *text + "'");
    value = *text == "true";
  }
  void JointValues(const char* key, std::vector<double>& values, const FieldInfo& info) override {
    const std::string* text = Take(key, info);
    if (text) values = ParseList(*text, Flag(key));
  }
  void Matrix(const char* key, std::vector<std::vector<double>>& rows, const FieldInfo& info) override {
    const std::string* text = Take(key, info);
    if (!text) return;
    rows.clear();
    std::stringstream in(*text);
    for (std::string row; std::getline(in, row, ';');) rows.push_back(ParseList(row, Flag(key)));
    if (text->empty() || text->back() == ';') {
      throw InputError(Flag(key) + ": expected rows of comma-separated numbers separated by ';', with no empty row, got '" +
                       *text + "'");
    }
  }
  void ChoiceIndex(const char* key, std::size_t& index, const std::vector<std::string>& names,
                   const FieldInfo& info) override {
    const std::string* text = Take(key, info, names);
    if (!text) return;
    const auto it = std::find(names.begin(), names.end(), *text);
    if (it == names.end()) throw InputError(Flag(key) + ": expected " + Join(names, " | ") + ", got '" + *text + "'");
    index = static_cast<std::size_t>(it - names.begin());
  }

  // after the walk: a key given that the law does not have
  void RejectUnused(const LawEntry& law) const {
    for (const auto& [key, value] : given_) {
      if (used_.count(key)) continue;
      const std::vector<std::string> keys = law.keys();
      throw InputError(Flag(key.c_str()) + ": the " + law.name + " law has no parameter '" + key + "'; its parameters: " +
                       (keys.empty() ? std::string("none") : Join(keys, ", ")));
    }
  }

 private:
  // the named flag of a field that has one, else --param KEY
  static std::string Flag(const char* key) {
    for (const char* named : {"lambda", "k", "mode"}) {
      if (std::strcmp(key, named) == 0) return std::string("--") + key;
    }
    return std::strcmp(key, "gravity_aware") == 0 ? "--gravity-aware" : std::string("--param ") + key;
  }
  // the value given for `key`, or nullptr; InputError for a required field not given, with an
  // example value (`example`: a choice's names, else a number)
  const std::string* Take(const char* key, const FieldInfo& info, const std::vector<std::string>& choices = {}) {
    const auto it = given_.find(key);
    if (it == given_.end()) {
      if (info.required) {
        const std::string flag = Flag(key), unit = *info.unit ? std::string(" (") + info.unit + ")" : "";
        const std::string wanted = choices.empty() ? std::string(key) + (info.positive ? " > 0" : "") : Join(choices, " | ");
        throw InputError(flag + ": the " + law_ + " law needs " + wanted + unit + ", e.g. " + flag +
                         (flag.compare(0, 7, "--param") == 0 ? "=" : " ") + (choices.empty() ? "50" : choices.front()));
      }
      return nullptr;
    }
    used_.insert(key);
    return &it->second;
  }
  std::string law_;
  std::map<std::string, std::string> given_;
  std::set<std::string> used_;
};

// The law and its parameters from the flags, checked before the model is even loaded.
StiffnessSpec SpecFromFlags(const ModesOptions& o) {
  const LawEntry* law = FindLaw(o.law);
  if (!law) throw InputError("--stiffness: expected " + LawNames() + ", got '" + o.law + "'");
  std::map<std::string, std::string> given;
  for (const std::string& item : o.params) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--param: expected KEY=VALUE, got '" + item + "'");
    if (!given.emplace(item.substr(0, eq), item.substr(eq + 1)).second) {
      throw InputError("--param " + item.substr(0, eq) + ": given twice");
    }
  }
  // the named flags are the fields of those names (the paper's laws)
  auto named = [&](const char* key, const std::string& value) {
    if (!value.empty() && !given.emplace(key, value).second) throw InputError(std::string("--") + key + " and --param " + key + ": give it once");
  };
  named("lambda", o.lambda);
  named("k", o.k);
  if (o.mode_given) named("mode", o.mode);
  if (o.gravity_aware) named("gravity_aware", "true");
  StiffnessSpec spec;
  spec.law = o.law;
  spec.allow_indefinite = o.gravity_aware;
  LawParams params = law->defaults;
  FlagParams reader(law->name, given);
  params.VisitFields(reader);
  reader.RejectUnused(*law);
  spec.params = std::move(params);
  return spec;
}

// A stiffness-law message ("k: expected ...") in the words of this command's flags.
std::string InFlags(const std::string& message, const std::string& law) {
  static const std::pair<const char*, const char*> kFlags[] = {
      {"k:", "--k:"}, {"lambda:", "--lambda:"}, {"mode:", "--mode:"}, {"law:", "--stiffness:"},
      {"gravity_aware:", "--gravity-aware:"}};
  for (const auto& [key, flag] : kFlags) {
    if (message.compare(0, std::strlen(key), key) == 0) return flag + message.substr(std::strlen(key));
  }
  if (const LawEntry* entry = FindLaw(law)) {
    for (const std::string& key : entry->keys()) {
      if (message.compare(0, key.size() + 1, key + ":") == 0) return "--param " + message;
    }
  }
  return message;
}

// --joints j1,j2,...: distinct names of the model's hinge and slide joints, at least one.
std::vector<std::string> ParseJointNames(const std::string& text, const mjModel* m) {
  std::vector<std::string> known;
  for (const ScalarJoint& j : ScalarJoints(m)) known.push_back(j.name);
  const std::string expected = "; the model's hinge and slide joints: " + Join(known, ", ");
  std::vector<std::string> names;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (item.empty()) throw InputError("--joints: an empty joint name in '" + text + "'" + expected);
    if (std::find(known.begin(), known.end(), item) == known.end()) {
      throw InputError("--joints: unknown joint '" + item + "'" + expected);
    }
    if (std::find(names.begin(), names.end(), item) != names.end()) {
      throw InputError("--joints: joint '" + item + "' given twice in '" + text + "'; give each joint once");
    }
    names.push_back(item);
  }
  if (names.empty() || text.back() == ',') {
    throw InputError("--joints: expected comma-separated joint names, got '" + text + "'" + expected);
  }
  return names;
}

// a dof's name: its joint's, with the dof's index within a joint of several dofs
std::string DofName(const mjModel* m, int dof) {
  const int j = m->dof_jntid[dof];
  const char* name = mj_id2name(m, mjOBJ_JOINT, j);
  std::string text = name ? name : "joint " + std::to_string(j);
  if (m->jnt_type[j] == mjJNT_FREE || m->jnt_type[j] == mjJNT_BALL) text += "[" + std::to_string(dof - m->jnt_dofadr[j]) + "]";
  return text;
}

int PrintModes(const ModesOptions& o, const mjModel* m) {
  std::vector<double> q(m->qpos0, m->qpos0 + m->nq);
  if (!o.at.empty()) {
    q = ParseList(o.at, "--at");
    if (static_cast<int>(q.size()) != m->nq) {
      throw InputError("--at: expected " + std::to_string(m->nq) + " values, got " + std::to_string(q.size()));
    }
  }
  StiffnessSpec spec = SpecFromFlags(o);
  if (o.joints_given) spec.joints = ParseJointNames(o.joints, m);
  const BuiltStiffness built = BuildStiffness(m, spec, q);
  const Eigen::MatrixXd K_total = o.gravity ? Eigen::MatrixXd(built.K_ref + built.G_ref) : built.K_ref;
  Modes modes;
  // the joints the modes' ζ run over: the law's, or every dof for a free rest under gravity
  std::vector<std::string> law_joints;
  for (const ScalarJoint& j : built.joints) law_joints.push_back(j.name);
  std::vector<std::string> zeta_names = law_joints;
  std::optional<SubsetModes> subset;
  std::vector<std::string> others;
  if (!o.joints_given) {
    modes = SolveModes(K_total, built.M_ref);
  } else {
    // the whole M (and G) at q: the subset's blocks and its coupling to the rest
    DataPtr scratch = MakeData(m);
    const Eigen::VectorXd q_full = Eigen::Map<const Eigen::VectorXd>(q.data(), m->nq);
    const Eigen::MatrixXd M = MassMatrix(m, scratch.get(), q_full);
    const Eigen::MatrixXd G = o.gravity ? GravityStiffness(m, scratch.get(), q_full) : Eigen::MatrixXd();
    std::vector<int> a;
    for (const ScalarJoint& j : built.joints) a.push_back(j.dof_adr);
    subset = SolveSubsetModes(built.K_ref, M, a, G);
    for (int dof = 0; dof < m->nv; ++dof) {
      if (std::find(a.begin(), a.end(), dof) == a.end()) others.push_back(DofName(m, dof));
    }
    const bool held = o.others == "held";
    modes = held ? subset->held : subset->free;
    if (!held && subset->free_every_dof) {
      zeta_names.clear();
      for (int dof = 0; dof < m->nv; ++dof) zeta_names.push_back(DofName(m, dof));
    }
  }
  const double spread = FrequencySpread(modes);
  const bool single = spread <= kSingleFrequencyTolerance;  // false for NaN (an unstable mode)
  // the 2n modes with the motors: K on the law's joints, G (with --gravity) on their link side
  std::optional<MotorModesReport> motor;
  if (o.motor_inertia_given) {
    motor = SolveMotorModesReport(ParseMotorInertia(o.motor_inertia), built.K_ref, built.M_ref,
                                  o.gravity ? built.G_ref : Eigen::MatrixXd(), law_joints,
                                  spec.law == "scaled_inertia", built.omega_nominal);
  }

  if (o.json) {
    nlohmann::ordered_json j;
    j["model"] = o.model;
    j["law"] = built.law->Describe();
    j["at"] = q;
    j["gravity_stiffness_included"] = o.gravity;
    if (subset) {
      j["joints"] = law_joints;
      j["others"] = o.others;
      j["other_joints"] = others;
      j["zeta_joints"] = zeta_names;
      nlohmann::ordered_json c;
      c["max_relative_mass_entry"] = subset->coupling;
      c["joint"] = subset->coupling_a >= 0 ? DofName(m, subset->coupling_a) : "";
      c["other_joint"] = subset->coupling_b >= 0 ? DofName(m, subset->coupling_b) : "";
      c["omega_held_rad_s"] = std::vector<double>(subset->held.omega.data(), subset->held.omega.data() + subset->held.omega.size());
      c["omega_free_rad_s"] = std::vector<double>(subset->free.omega.data(), subset->free.omega.data() + subset->free.omega.size());
      j["inertial_coupling"] = c;
    }
    j["freq_spread"] = std::isfinite(spread) ? nlohmann::ordered_json(spread) : nlohmann::ordered_json(nullptr);
    j["single_frequency"] = single;
    for (int i = 0; i < modes.lambda.size(); ++i) {
      nlohmann::ordered_json mode;
      mode["lambda"] = modes.lambda[i];
      mode["omega_rad_s"] = modes.omega[i];
      mode["frequency_hz"] = modes.omega[i] / (2 * M_PI);
      mode["zeta"] = std::vector<double>(modes.zeta.col(i).data(), modes.zeta.col(i).data() + modes.zeta.rows());
      j["modes"].push_back(mode);
    }
    if (motor) j["motor_modes"] = MotorModesJson(*motor);
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "model " << o.model << ", " << built.law->Describe() << (o.gravity ? ", with gravity stiffness G" : "")
            << "\nat q = [";
  for (size_t i = 0; i < q.size(); ++i) std::cout << (i ? ", " : "") << q[i];
  // each number right-aligned in its own column, at least two spaces from the next
  const auto number = ColumnNumber;
  std::cout << "]\n\n  mode     lambda (1/s²)     omega (rad/s)      f (Hz)    zeta (mass-normalised:";
  for (const std::string& name : zeta_names) std::cout << " " << name;
  std::cout << ")\n";
  for (int i = 0; i < modes.lambda.size(); ++i) {
    std::cout << "  " << std::setw(4) << i + 1 << std::setw(18) << number(modes.lambda[i], 6) << std::setw(18)
              << number(modes.omega[i], 6) << std::setw(12) << number(modes.omega[i] / (2 * M_PI), 4) << "    [";
    for (int r = 0; r < modes.zeta.rows(); ++r) std::cout << (r ? ", " : "") << number(modes.zeta(r, i), 6);
    std::cout << "]\n";
  }
  if (subset) {
    // which case the table shows, and how far the other case is from it
    auto omegas = [&](const Modes& md) {
      std::string text;
      for (int i = 0; i < md.omega.size(); ++i) text += (i ? ", " : "") + number(md.omega[i], 6);
      return text;
    };
    std::cout << "\njoints taking part: " << Join(law_joints, ", ")
              << " (the law acts on them only)\n";
    if (others.empty()) {
      std::cout << "other joints: none (every joint takes part)\n";
    } else {
      std::cout << "other joints: " << Join(others, ", ") << ", "
                << (o.others == "held" ? "held (--others held: locked, as a virtual run's inactive joints)"
                                       : "free without springs (--others free: as in a free run)")
                << "\n  inertial coupling to them: max |M_ab|/√(M_aa·M_bb) = " << number(subset->coupling, 6) << " ("
                << DofName(m, subset->coupling_a) << " to " << DofName(m, subset->coupling_b) << ")"
                << "\n  omega (rad/s), others held: " << omegas(subset->held) << "   (λ M_aa ζ = K ζ)"
                << "\n  omega (rad/s), others free: " << omegas(subset->free)
                << (subset->free_every_dof ? "   (every joint, with G: λ M ζ = (K ⊕ 0 + G) ζ)" : "   (λ S ζ = K ζ, S = M_aa − M_ab M_bb⁻¹ M_ba)");
      if (!subset->free_every_dof) {
        std::cout << "\n  free/held ω ratio, modes paired in ascending order: ";
        for (int i = 0; i < subset->held.omega.size(); ++i) {
          std::cout << (i ? ", " : "") << number(subset->free.omega[i] / subset->held.omega[i], 6);
        }
      }
      std::cout << "\n";
    }
  }
  std::cout << "\nsingle frequency" << (subset ? " (others " + o.others + ")" : std::string()) << ": "
            << (single ? "yes" : "no") << ", predicted freq_spread (ω_max − ω_min)/mean = " << number(spread, 6) << "\n";
  if (motor) PrintMotorModes(*motor);
  for (const std::string& w : built.warnings) std::cout << "\nwarning: " << w << "\n";
  return 0;
}

}  // namespace

Command AddModes(CLI::App& app) {
  auto* cmd = app.add_subcommand("modes", "eigenmodes λ_i M ζ_i = K ζ_i (Eq. 3) of a stiffness law at a configuration");
  auto o = std::make_shared<ModesOptions>();
  cmd->add_option("model", o->model, "MJCF model file")->required();
  cmd->add_option("--stiffness", o->law, "law: " + LawNames());
  cmd->add_option("--param", o->params, "a parameter of the law, KEY=VALUE (any registered law; repeat it)");
  cmd->add_option("--lambda", o->lambda, "λ_s for scaled_inertia, 1/s²");
  cmd->add_option("--k", o->k, "diagonal stiffness, one value or comma-separated per joint, N·m/rad");
  cmd->add_option("--mode", o->mode, "scaled_inertia: fixed | configuration")->each([o](const std::string&) { o->mode_given = true; });
  cmd->add_option("--at", o->at, "configuration q, comma-separated rad (default: the model's qpos0)");
  cmd->add_flag("--gravity", o->gravity, "include the gravity stiffness G = ∂g/∂q in the linearisation");
  cmd->add_flag("--gravity-aware", o->gravity_aware, "scaled_inertia: K = λ·M(q) − G(q)");
  cmd->add_option("--joints", o->joints, "the joints the law acts on, comma-separated names (as a scenario's joints:); default every joint")
      ->each([o](const std::string&) { o->joints_given = true; });
  cmd->add_option("--others", o->others, "with --joints, the other joints: free (no spring, as in a free run; default) | held (locked)")
      ->each([o](const std::string&) { o->others_given = true; });
  cmd->add_option("--motor-inertia", o->motor_inertia,
                  "the motors' inertia B, kg·m² (kg for a slide): b (every motor), b1,b2,... (one per joint) or scaled:β "
                  "(B = β·M); adds the 2n modes of [M 0; 0 B] ẍ + [K −K; −K K] x = 0 (with --gravity, G on the link side); "
                  "not with --joints")
      ->each([o](const std::string&) { o->motor_inertia_given = true; });
  cmd->add_flag("--json", o->json, "print JSON instead of a table");
  return [o] {
    CheckInputPath(o->model, "model file");
    try {
      if (o->others != "free" && o->others != "held") throw InputError("--others: expected free | held, got '" + o->others + "'");
      if (o->others_given && !o->joints_given) throw InputError("--others: only with --joints (without it every joint takes part)");
      if (o->motor_inertia_given && o->joints_given) {
        // the joints outside the law would have no spring and no motor: not Spong's model
        throw InputError("--motor-inertia: not with --joints (the other joints would have no spring and no motor, so the "
                         "2n-DoF model is not defined for them); give the law every joint");
      }
      if (o->motor_inertia_given) ParseMotorInertia(o->motor_inertia);
      SpecFromFlags(*o);
    } catch (const InputError& e) {
      throw InputError("modes " + o->model + ": " + e.what());
    }
    const ModelPtr m = LoadModel(o->model);  // its errors start with the file
    try {
      return PrintModes(*o, m.get());
    } catch (const InputError& e) {
      throw InputError("modes " + o->model + ": " + InFlags(e.what(), o->law));
    }
  };
}

}  // namespace xstiff::cli
