#include "sim/recording_row.h"

namespace xstiff {

RunEnergies ComputeRunEnergies(const mjModel* m, const mjData* d, double spring) {
  RunEnergies e;
  std::vector<mjtNum> Mqd(m->nv);
  mj_mulM(m, d, Mqd.data(), d->qvel);
  e.kinetic = 0.5 * mju_dot(Mqd.data(), d->qvel, m->nv);
  for (int b = 1; b < m->nbody; ++b) e.gravity -= m->body_mass[b] * mju_dot3(m->opt.gravity, d->xipos + 3 * b);
  e.spring = spring;
  return e;
}

std::vector<std::string> RecordingColumns(const std::vector<ScalarJoint>& joints) {
  std::vector<std::string> columns = {"time"};
  for (const ScalarJoint& j : joints) columns.push_back("q:" + j.name);
  for (const ScalarJoint& j : joints) columns.push_back("qd:" + j.name);
  for (const char* c : {"ee:x", "ee:y", "ee:z", "E:kin", "E:spring", "E:gravity", "E:total"}) columns.push_back(c);
  return columns;
}

size_t FillRecordingRow(const mjData* d, const std::vector<ScalarJoint>& joints, int site, const RunEnergies& e,
                        double* row) {
  return FillRecordingRow(d, joints, RecordPoint{mjOBJ_SITE, site}, e, row);
}

size_t FillRecordingRow(const mjData* d, const std::vector<ScalarJoint>& joints, RecordPoint point, const RunEnergies& e,
                        double* row) {
  const mjtNum* ee = RecordPointPosition(d, point);
  size_t c = 0;
  row[c++] = d->time;
  for (const ScalarJoint& j : joints) row[c++] = d->qpos[j.qpos_adr];
  for (const ScalarJoint& j : joints) row[c++] = d->qvel[j.dof_adr];
  for (int k = 0; k < 3; ++k) row[c++] = ee[k];
  row[c++] = e.kinetic;
  row[c++] = e.spring;
  row[c++] = e.gravity;
  row[c++] = e.total();
  return c;
}

}  // namespace xstiff
