// xstiff modes MODEL --stiffness LAW ... --at q: the eigenmodes of Eq. (3) at a configuration.
// Every error names the model file and the flag that was wrong.
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/modes.h"
#include "commands.h"
#include "common/errors.h"
#include "common/input_file.h"
#include "common/join.h"
#include "model/model.h"
#include "stiffness/diagonal_law.h"
#include "stiffness/scaled_inertia_law.h"
#include "stiffness/stiffness_builder.h"

namespace xstiff::cli {
namespace {

struct ModesOptions {
  std::string model, law = "scaled_inertia", mode = "fixed", at, k;
  double lambda = 0;
  bool gravity = false, gravity_aware = false, json = false;
};

std::vector<double> ParseList(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v)) {
      throw InputError(option + ": expected comma-separated numbers, got '" + text + "'");
    }
    values.push_back(v);
  }
  if (values.empty()) throw InputError(option + ": expected comma-separated numbers, got '" + text + "'");
  return values;
}

// What each law needs from the command line, checked before the model is even loaded.
void CheckLawFlags(const ModesOptions& o) {
  if (o.law != "diagonal" && o.law != "scaled_inertia" && o.law != "none") {
    throw InputError("--stiffness: expected diagonal | scaled_inertia | none, got '" + o.law + "'");
  }
  if (o.law == "diagonal" && o.k.empty()) {
    throw InputError("--k: the diagonal law needs a stiffness: --k 50 (every joint) or --k 50,20 (one per joint), N·m/rad");
  }
  if (o.law == "scaled_inertia" && !(o.lambda > 0)) {
    throw InputError("--lambda: the scaled_inertia law needs λ_s > 0, e.g. --lambda 50 (1/s²)");
  }
}

// A stiffness-law message ("k: expected ...") in the words of this command's flags.
std::string InFlags(const std::string& message) {
  static const std::pair<const char*, const char*> kFlags[] = {
      {"k:", "--k:"}, {"lambda:", "--lambda:"}, {"mode:", "--mode:"}, {"law:", "--stiffness:"},
      {"gravity_aware:", "--gravity-aware:"}};
  for (const auto& [key, flag] : kFlags) {
    if (message.compare(0, std::strlen(key), key) == 0) return flag + message.substr(std::strlen(key));
  }
  return message;
}

int PrintModes(const ModesOptions& o, const mjModel* m) {
  std::vector<double> q(m->qpos0, m->qpos0 + m->nq);
  if (!o.at.empty()) {
    q = ParseList(o.at, "--at");
    if (static_cast<int>(q.size()) != m->nq) {
      throw InputError("--at: expected " + std::to_string(m->nq) + " values, got " + std::to_string(q.size()));
    }
  }
  StiffnessSpec spec;
  spec.law = o.law;
  spec.allow_indefinite = o.gravity_aware;
  if (spec.law == "scaled_inertia") {
    ScaledInertiaParams p;
    p.lambda = o.lambda;
    if (!FromName(kStiffnessModeNames, o.mode, p.mode)) {
      throw InputError("--mode: expected " + Join(NamesOf(kStiffnessModeNames), " | ") + ", got '" + o.mode + "'");
    }
    p.gravity_aware = o.gravity_aware;
    spec.params = p;
  } else if (spec.law == "diagonal") {
    DiagonalParams p;
    if (!o.k.empty()) p.k = ParseList(o.k, "--k");
    spec.params = p;
  }
  const BuiltStiffness built = BuildStiffness(m, spec, q);
  const Eigen::MatrixXd K_total = o.gravity ? Eigen::MatrixXd(built.K_ref + built.G_ref) : built.K_ref;
  const Modes modes = SolveModes(K_total, built.M_ref);

  if (o.json) {
    nlohmann::ordered_json j;
    j["model"] = o.model;
    j["law"] = built.law->Describe();
    j["at"] = q;
    j["gravity_stiffness_included"] = o.gravity;
    for (int i = 0; i < modes.lambda.size(); ++i) {
      nlohmann::ordered_json mode;
      mode["lambda"] = modes.lambda[i];
      mode["omega_rad_s"] = modes.omega[i];
      mode["frequency_hz"] = modes.omega[i] / (2 * M_PI);
      mode["zeta"] = std::vector<double>(modes.zeta.col(i).data(), modes.zeta.col(i).data() + modes.zeta.rows());
      j["modes"].push_back(mode);
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "model " << o.model << ", " << built.law->Describe() << (o.gravity ? ", with gravity stiffness G" : "")
            << "\nat q = [";
  for (size_t i = 0; i < q.size(); ++i) std::cout << (i ? ", " : "") << q[i];
  std::cout << "]\n\n  mode   lambda (1/s²)   omega (rad/s)   f (Hz)    zeta (mass-normalised:";
  for (const ScalarJoint& j : built.joints) std::cout << " " << j.name;
  std::cout << ")\n";
  for (int i = 0; i < modes.lambda.size(); ++i) {
    std::cout << "  " << std::setw(4) << i + 1 << std::fixed << std::setprecision(6) << std::setw(16)
              << modes.lambda[i] << std::setw(16) << modes.omega[i] << std::setw(10) << std::setprecision(4)
              << modes.omega[i] / (2 * M_PI) << "    [" << std::setprecision(6);
    for (int r = 0; r < modes.zeta.rows(); ++r) std::cout << (r ? ", " : "") << modes.zeta(r, i);
    std::cout << "]\n" << std::defaultfloat;
  }
  for (const std::string& w : built.warnings) std::cout << "\nwarning: " << w << "\n";
  return 0;
}

}  // namespace

Command AddModes(CLI::App& app) {
  auto* cmd = app.add_subcommand("modes", "eigenmodes λ_i M ζ_i = K ζ_i (Eq. 3) of a stiffness law at a configuration");
  auto o = std::make_shared<ModesOptions>();
  cmd->add_option("model", o->model, "MJCF model file")->required();
  cmd->add_option("--stiffness", o->law, "law: diagonal | scaled_inertia | none");
  cmd->add_option("--lambda", o->lambda, "λ_s for scaled_inertia, 1/s²");
  cmd->add_option("--k", o->k, "diagonal stiffness, one value or comma-separated per joint, N·m/rad");
  cmd->add_option("--mode", o->mode, "scaled_inertia: fixed | configuration");
  cmd->add_option("--at", o->at, "configuration q, comma-separated rad (default: the model's qpos0)");
  cmd->add_flag("--gravity", o->gravity, "include the gravity stiffness G = ∂g/∂q in the linearisation");
  cmd->add_flag("--gravity-aware", o->gravity_aware, "scaled_inertia: K = λ·M(q) − G(q)");
  cmd->add_flag("--json", o->json, "print JSON instead of a table");
  return [o] {
    CheckInputPath(o->model, "model file");
    try {
      CheckLawFlags(*o);
    } catch (const InputError& e) {
      throw InputError("modes " + o->model + ": " + e.what());
    }
    const ModelPtr m = LoadModel(o->model);  // its errors start with the file
    try {
      return PrintModes(*o, m.get());
    } catch (const InputError& e) {
      throw InputError("modes " + o->model + ": " + InFlags(e.what()));
    }
  };
}

}  // namespace xstiff::cli
