#include "sim/constraint_log.h"

#include <cmath>
#include <cstdio>

namespace xstiff {
namespace {

// More contact pairs than this are counted together under "(other pairs)": a model dragged
// along a floor touches hundreds of geom pairs and metrics.json stays readable.
constexpr size_t kMaxSources = 64;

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

// the source of constraint row i: (kind, name)
std::pair<std::string, std::string> SourceOf(const mjModel* m, const mjData* d, int i) {
  const int id = d->efc_id[i];
  switch (d->efc_type[i]) {
    case mjCNSTR_EQUALITY: return {"equality", EqualityName(m, id)};
    case mjCNSTR_FRICTION_DOF: return {"dof_friction", Named(m, mjOBJ_JOINT, m->dof_jntid[id], "joint")};
    case mjCNSTR_FRICTION_TENDON: return {"tendon_friction", Named(m, mjOBJ_TENDON, id, "tendon")};
    case mjCNSTR_LIMIT_JOINT: return {"joint_limit", Named(m, mjOBJ_JOINT, id, "joint")};
    case mjCNSTR_LIMIT_TENDON: return {"tendon_limit", Named(m, mjOBJ_TENDON, id, "tendon")};
    default: {
      const mjContact& c = d->contact[id];
      return {"contact", GeomName(m, c.geom1) + "/" + GeomName(m, c.geom2)};
    }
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

void ConstraintLog::Observe(const mjModel* m, const mjData* d, double t) {
  std::map<std::pair<std::string, std::string>, double> now;  // this step's |force| per source
  for (int i = 0; i < d->nefc; ++i) {
    if (d->efc_force[i] == 0) continue;
    std::pair<std::string, std::string> source = SourceOf(m, d, i);
    if (source.first == "contact" && !sources_.count(source) && !now.count(source) && sources_.size() >= kMaxSources) {
      source.second = "(other pairs)";
    }
    now[source] += std::abs(d->efc_force[i]);
  }
  for (const auto& [source, force] : now) {
    ConstraintActivity& a = sources_[source];
    if (a.steps == 0) {
      a.kind = source.first;
      a.name = source.second;
      a.first_time = t;
    }
    ++a.steps;
    a.last_time = t;
    if (!(force <= a.peak_force)) a.peak_force = force;  // a NaN force is kept: it says something
  }
}

std::vector<ConstraintActivity> ConstraintLog::Activity() const {
  std::vector<ConstraintActivity> out;
  for (const auto& [source, a] : sources_) out.push_back(a);
  return out;
}

std::string ConstraintLog::ActingNear(double t, double window) const {
  std::string out;
  for (const auto& [source, a] : sources_) {
    if (a.last_time < t - window) continue;
    out += (out.empty() ? "" : ", ") + Describe(a);
  }
  return out;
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
