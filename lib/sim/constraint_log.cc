#include "sim/constraint_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace xstiff {
namespace {

// More contact pairs than this are counted together under "(other pairs)": a model dragged
// along a floor touches hundreds of geom pairs and metrics.json stays readable.
constexpr size_t kMaxContactPairs = 64;
constexpr int kContact = mjCNSTR_CONTACT_FRICTIONLESS;  // the three contact types count as one
constexpr int kOtherPairs = -2;                          // the id of the lumped pairs

std::string Named(const mjModel* m, int type, int id, const char* what) {
  const char* name = mj_id2name(m, type, id);
  if (name && *name) return name;
  return std::string(what) + " #" + std::to_string(id);
}

std::string GeomName(const mjModel* m, int geom) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
  if (name && *name) return name;
  return Named(m, mjOBJ_BODY, m->geom_bodyid[geom], "body") + " geom #" + std::to_string(geom);
}

// an unnamed equality by what it ties: "joint finger_joint1/finger_joint2"
std::string EqualityName(const mjModel* m, int eq) {
  const char* name = mj_id2name(m, mjOBJ_EQUALITY, eq);
  if (name && *name) return name;
  int type = mjOBJ_BODY;
  const char* what = "body";
  switch (m->eq_type[eq]) {
    case mjEQ_JOINT: type = mjOBJ_JOINT, what = "joint"; break;
    case mjEQ_TENDON: type = mjOBJ_TENDON, what = "tendon"; break;
    case mjEQ_DISTANCE: type = mjOBJ_GEOM, what = "geom"; break;
    default: break;  // connect, weld: bodies
  }
  std::string out = std::string(what) + " " + Named(m, type, m->eq_obj1id[eq], what);
  if (m->eq_obj2id[eq] >= 0) out += "/" + Named(m, type, m->eq_obj2id[eq], what);
  return out;
}

// (kind, name) of a source
std::pair<std::string, std::string> Describe(const mjModel* m, int group, int id, int id2) {
  switch (group) {
    case mjCNSTR_EQUALITY: return {"equality", EqualityName(m, id)};
    case mjCNSTR_FRICTION_DOF: return {"dof_friction", Named(m, mjOBJ_JOINT, m->dof_jntid[id], "joint")};
    case mjCNSTR_FRICTION_TENDON: return {"tendon_friction", Named(m, mjOBJ_TENDON, id, "tendon")};
    case mjCNSTR_LIMIT_JOINT: return {"joint_limit", Named(m, mjOBJ_JOINT, id, "joint")};
    case mjCNSTR_LIMIT_TENDON: return {"tendon_limit", Named(m, mjOBJ_TENDON, id, "tendon")};
    default: return {"contact", id == kOtherPairs ? "(other pairs)" : GeomName(m, id) + "/" + GeomName(m, id2)};
  }
}

const char* Spoken(const std::string& kind) {
  if (kind == "joint_limit") return "joint limit";
  if (kind == "tendon_limit") return "tendon limit";
  if (kind == "dof_friction") return "friction loss of";
  if (kind == "tendon_friction") return "friction loss of tendon";
  return kind.c_str();
}

std::string Describe(const ConstraintActivity& a) {
  char peak[64];
  std::snprintf(peak, sizeof peak, "%.4g", a.peak_force);
  return std::string(Spoken(a.kind)) + " '" + a.name + "' (peak force " + peak + ")";
}

}  // namespace

void ConstraintLog::Observe(const mjData* d, double t) {
  std::map<Source, double> now;  // this step's |force| per source
  size_t pairs = 0;
  for (const auto& [source, tally] : sources_) pairs += std::get<0>(source) == kContact ? 1 : 0;
  for (int i = 0; i < d->nefc; ++i) {
    if (d->efc_force[i] == 0) continue;
    const int type = d->efc_type[i], id = d->efc_id[i];
    Source source{type, id, -1};
    if (type >= mjCNSTR_CONTACT_FRICTIONLESS) {
      source = {kContact, d->contact[id].geom1, d->contact[id].geom2};
      if (!sources_.count(source) && !now.count(source) && pairs >= kMaxContactPairs) source = {kContact, kOtherPairs, -1};
      if (!sources_.count(source) && !now.count(source)) ++pairs;
    }
    now[source] += std::abs(d->efc_force[i]);
  }
  for (const auto& [source, force] : now) {
    Tally& a = sources_[source];
    if (a.steps == 0) a.first_time = t;
    ++a.steps;
    a.last_time = t;
    if (!(force <= a.peak_force)) a.peak_force = force;  // a NaN force is kept: it says something
  }
}

std::vector<ConstraintActivity> ConstraintLog::Activity(const mjModel* m) const {
  std::vector<ConstraintActivity> out;
  for (const auto& [source, t] : sources_) {
    const auto [kind, name] = Describe(m, std::get<0>(source), std::get<1>(source), std::get<2>(source));
    out.push_back({kind, name, t.steps, t.first_time, t.last_time, t.peak_force});
  }
  std::sort(out.begin(), out.end(), [](const ConstraintActivity& a, const ConstraintActivity& b) {
    return std::tie(a.kind, a.name) < std::tie(b.kind, b.name);
  });
  return out;
}

std::string ConstraintLog::WithActingBefore(const mjModel* m, const std::string& reason, double t, double window) const {
  std::string acting;
  for (const ConstraintActivity& a : Activity(m)) {
    if (a.last_time < t - window) continue;
    acting += (acting.empty() ? "" : ", ") + Describe(a);
  }
  return acting.empty() ? reason : reason + "; constraints acting just before: " + acting;
}

std::string ConstraintWarning(const std::vector<ConstraintActivity>& activity) {
  std::string out;
  for (const ConstraintActivity& a : activity) {
    if (!IsHit(a)) continue;
    char times[96];
    std::snprintf(times, sizeof times, " acted in %ld steps from t = %.4g s to %.4g s", a.steps, a.first_time,
                  a.last_time);
    out += (out.empty() ? "" : "; ") + Describe(a) + times;
  }
  return out;
}

}  // namespace xstiff
