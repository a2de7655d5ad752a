#include "model/model_validation.h"

#include <mujoco/mjxmacro.h>

#include <cmath>
#include <cstring>
#include <sstream>
#include <type_traits>

#include "common/errors.h"

namespace xstiff {
namespace {

// The mjModel arrays whose rows are one kind of element, by field-name prefix.
struct ElementKind {
  const char* prefix;
  mjtObj type;
  const char* word;
};
constexpr ElementKind kKinds[] = {
    {"body_", mjOBJ_BODY, "body"},        {"jnt_", mjOBJ_JOINT, "joint"},     {"geom_", mjOBJ_GEOM, "geom"},
    {"site_", mjOBJ_SITE, "site"},        {"cam_", mjOBJ_CAMERA, "camera"},   {"light_", mjOBJ_LIGHT, "light"},
    {"mesh_", mjOBJ_MESH, "mesh"},        {"skin_", mjOBJ_SKIN, "skin"},      {"hfield_", mjOBJ_HFIELD, "height field"},
    {"mat_", mjOBJ_MATERIAL, "material"}, {"pair_", mjOBJ_PAIR, "contact pair"}, {"eq_", mjOBJ_EQUALITY, "equality"},
    {"tendon_", mjOBJ_TENDON, "tendon"},  {"actuator_", mjOBJ_ACTUATOR, "actuator"}, {"sensor_", mjOBJ_SENSOR, "sensor"},
    {"numeric_", mjOBJ_NUMERIC, "numeric"}, {"tuple_", mjOBJ_TUPLE, "tuple"}, {"key_", mjOBJ_KEY, "keyframe"},
};

// Field suffixes in words; the field's own name is given beside them.
const char* Quantity(const std::string& suffix) {
  static const std::pair<const char*, const char*> kWords[] = {
      {"pos", "position"}, {"quat", "orientation"}, {"ipos", "inertial position"}, {"iquat", "inertial orientation"},
      {"mass", "mass"},    {"inertia", "inertia"},  {"size", "size"},   {"axis", "axis"},   {"range", "range"},
      {"stiffness", "stiffness"}, {"damping", "damping"}, {"armature", "armature"}, {"frictionloss", "friction loss"},
      {"friction", "friction"}, {"rgba", "colour"}, {"gear", "gear"}, {"gainprm", "gain"}, {"biasprm", "bias"},
      {"data", "value"}};
  for (const auto& [field, word] : kWords) {
    if (suffix == field) return word;
  }
  return nullptr;
}

std::string ElementName(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  return name && *name ? "'" + std::string(name) + "'" : "#" + std::to_string(id);
}

// The joint that owns row `row` of a qpos-sized (nq) or dof-sized (nv) array.
int JointOfRow(const mjModel* m, int row, bool dof) {
  if (dof) return m->dof_jntid[row];
  int owner = -1;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_qposadr[j] <= row) owner = j;
  }
  return owner;
}

[[noreturn]] void RefuseNonFinite(const mjModel* m, const std::string& label, const char* field, int rows, int row,
                                  int col, int cols, double value) {
  const std::string name = field;
  std::string what = "the model's " + name;
  for (const ElementKind& kind : kKinds) {
    const size_t n = std::strlen(kind.prefix);
    if (name.compare(0, n, kind.prefix) != 0) continue;
    // a row is an element only where the array has one row per element
    int count = 0;
    mjtObj type = kind.type;
    const int counts[] = {m->nbody, m->njnt,  m->ngeom, m->nsite,   m->ncam,    m->nlight,   m->nmesh,  m->nskin, m->nhfield,
                          m->nmat,  m->npair, m->neq,   m->ntendon, m->nu,      m->nsensor, m->nnumeric, m->ntuple, m->nkey};
    count = counts[&kind - kKinds];
    if (rows != count) break;
    const char* word = Quantity(name.substr(n));
    what = std::string(kind.word) + " " + ElementName(m, type, row) + " has a non-finite " + (word ? word : name.substr(n));
    break;
  }
  if (what.compare(0, 12, "the model's ") == 0 && (rows == m->nq || rows == m->nv) && m->njnt > 0 &&
      (name == "qpos0" || name == "qpos_spring" || name.compare(0, 4, "dof_") == 0)) {
    const int joint = JointOfRow(m, row, name.compare(0, 4, "dof_") == 0);
    const char* word = name.compare(0, 4, "dof_") == 0 ? Quantity(name.substr(4)) : nullptr;
    what = "joint " + ElementName(m, mjOBJ_JOINT, joint) + " has a non-finite " + (word ? word : name);
  } else if (what.compare(0, 12, "the model's ") == 0) {
    what += " has a non-finite value";
  }
  std::ostringstream text;
  text << label << ": " << what << " (" << name << "[" << row << "]";
  if (cols > 1) text << "[" << col << "]";
  text << " = " << value
       << "); xstiff needs finite model values";
  throw InputError(text.str());
}

template <typename T>
void CheckArray(const mjModel* m, const std::string& label, const char* field, const T* data, int rows, int cols) {
  if constexpr (std::is_floating_point_v<T>) {
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const double v = data[r * cols + c];
        if (!std::isfinite(v)) RefuseNonFinite(m, label, field, rows, r, c, cols, v);
      }
    }
  }
}

void CheckOption(const std::string& label, const char* field, const mjtNum* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (std::isfinite(v[i])) continue;
    std::ostringstream text;
    text << label << ": option " << field << " is non-finite (" << v[i] << "); xstiff needs finite model values";
    throw InputError(text.str());
  }
}

}  // namespace

void RequireFiniteModel(const mjModel* m, const std::string& label) {
  // the simulation options first: a NaN timestep or gravity is a clearer message than its effects
  const mjOption& o = m->opt;
  CheckOption(label, "timestep", &o.timestep, 1);
  CheckOption(label, "gravity", o.gravity, 3);
  CheckOption(label, "wind", o.wind, 3);
  CheckOption(label, "magnetic", o.magnetic, 3);
  CheckOption(label, "density", &o.density, 1);
  CheckOption(label, "viscosity", &o.viscosity, 1);
  CheckOption(label, "impratio", &o.impratio, 1);
  CheckOption(label, "tolerance", &o.tolerance, 1);
  CheckOption(label, "o_margin", &o.o_margin, 1);
  CheckOption(label, "o_solref", o.o_solref, mjNREF);
  CheckOption(label, "o_solimp", o.o_solimp, mjNIMP);

  // every real-valued array of mjModel, from MuJoCo's own list of its fields
  MJMODEL_POINTERS_PREAMBLE(m)
#define X(type, name, nr, nc) CheckArray(m, label, #name, m->name, m->nr, nc);
  MJMODEL_POINTERS
#undef X
}

void RequireElasticJoints(const mjModel* m, const std::string& label) {
  int scalar = 0;
  for (int j = 0; j < m->njnt; ++j) {
    const int type = m->jnt_type[j];
    if (type == mjJNT_HINGE || type == mjJNT_SLIDE) {
      ++scalar;
      continue;
    }
    throw InputError(label + ": joint " + ElementName(m, mjOBJ_JOINT, j) + " is a " +
                     (type == mjJNT_FREE ? "free" : "ball") +
                     " joint; xstiff supports hinge and slide joints only (a stiffness acts on scalar joint angles)");
  }
  if (scalar == 0) {
    throw InputError(label + ": the model has no hinge or slide joint: xstiff needs at least one elastic joint");
  }
}

}  // namespace xstiff
