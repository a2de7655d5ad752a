#include "render/recording_trajectory.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/errors.h"
#include "common/input_file.h"
#include "model/model.h"

namespace xstiff {

StateTrajectory TrajectoryFromRecording(const mjModel* m, const Recording& rec) {
  StateTrajectory traj;
  traj.nq = m->nq;
  traj.nv = m->nv;
  const int time = rec.Find("time");
  if (time < 0) throw InputError("the recording has no time column; nothing to render");
  // column of each scalar joint's position and velocity
  std::vector<int> q_col, qd_col;
  const std::vector<ScalarJoint> joints = ScalarJoints(m);
  for (const ScalarJoint& j : joints) {
    q_col.push_back(rec.Find("q:" + j.name));
    qd_col.push_back(rec.Find("qd:" + j.name));
    if (q_col.back() < 0 || qd_col.back() < 0) {
      throw InputError("the recording has no q:" + j.name + " / qd:" + j.name +
                       " column: it was not made with this model");
    }
  }
  std::vector<double> qpos(m->qpos0, m->qpos0 + m->nq), qvel(m->nv, 0.0);
  traj.time.reserve(rec.rows());
  traj.qpos.reserve(rec.rows() * m->nq);
  traj.qvel.reserve(rec.rows() * m->nv);
  for (size_t k = 0; k < rec.rows(); ++k) {
    for (size_t i = 0; i < joints.size(); ++i) {
      qpos[joints[i].qpos_adr] = rec.at(k, q_col[i]);
      qvel[joints[i].dof_adr] = rec.at(k, qd_col[i]);
    }
    traj.Append(rec.at(k, time), qpos.data(), qvel.data());
  }
  return traj;
}

Recording ReadRecordingCsv(const std::string& path) {
  // an output folder given to merge or report may hold anything under this name: a FIFO or a
  // device is refused, not waited on (the limit is far above any recording xstiff writes)
  std::istringstream in(ReadInputFile({path, "time series", std::size_t{1} << 30, InputContent::kText}));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> columns;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) columns.push_back(name);
  Recording rec(columns);
  std::vector<double> row(columns.size());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    size_t c = 0;
    const char* p = line.c_str();
    for (; c < row.size(); ++c) {
      char* end = nullptr;
      row[c] = std::strtod(p, &end);  // "nan", "inf" too
      if (end == p) break;
      p = *end == ',' ? end + 1 : end;
    }
    if (c != row.size()) throw RunError(path + ": a row does not have " + std::to_string(row.size()) + " numbers");
    rec.Append(row.data());
  }
  return rec;
}

StateTrajectory Decimate(const StateTrajectory& traj, size_t max_samples) {
  const size_t n = traj.Size();
  if (n <= max_samples || max_samples < 2) return traj;
  StateTrajectory out;
  out.nq = traj.nq;
  out.nv = traj.nv;
  for (size_t i = 0; i < max_samples; ++i) {
    const size_t k = i * (n - 1) / (max_samples - 1);
    out.Append(traj.time[k], traj.Qpos(k), traj.Qvel(k));
  }
  return out;
}

}  // namespace xstiff
