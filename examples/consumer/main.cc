// A MuJoCo program that is not xstiff: it loads a model whose <custom> fields carry the
// stiffness, attaches xstiff's plugin through the C API, steps with plain mj_step, and checks
// that both joints oscillate at √λ (zero-crossing period of q − q_ref within 1 %).
#include <mujoco/mujoco.h>
#include <xstiff/stiffness_c.h>

#include <cmath>
#include <cstdio>
#include <vector>

extern "C" const char* VersionSeenFromC(void);  // c_api.c: the header compiles as C

int main(int argc, char** argv) {
  char error[1000] = "";
  mjModel* m = argc == 2 ? mj_loadXML(argv[1], nullptr, error, sizeof error) : nullptr;
  if (!m) return std::fprintf(stderr, "usage: consumer MODEL.xml (%s)\n", error), 1;
  mjData* d = mj_makeData(m);
  mju_zero3(m->opt.gravity);  // gravity off: K alone sets the frequencies
  if (xstiff_attach(m, d) != XSTIFF_OK) return std::fprintf(stderr, "xstiff: %s\n", xstiff_last_error()), 1;
  const double lambda = m->numeric_data[m->numeric_adr[mj_name2id(m, mjOBJ_NUMERIC, "xstiff_lambda")]];
  const std::vector<double> q_ref(d->qpos, d->qpos + m->nq);  // attached at the current q
  d->qvel[0] = 0.05, d->qvel[1] = -0.03;                      // rad/s: small, the linear regime
  std::vector<double> prev(2, 0), first(2, 0), last(2, 0);
  std::vector<int> crossings(2, 0);
  while (d->time < 10) {
    mj_step(m, d);
    for (int j = 0; j < 2; ++j) {
      const double x = d->qpos[j] - q_ref[j];
      if ((prev[j] < 0) != (x < 0)) {  // a sign change: interpolate its time within the step
        const double t = d->time - m->opt.timestep * x / (x - prev[j]);
        if (crossings[j]++ == 0) first[j] = t;
        last[j] = t;
      }
      prev[j] = x;
    }
  }
  int failed = 0;
  for (int j = 0; j < 2; ++j) {
    // consecutive zero crossings are half a period apart
    const double omega = crossings[j] > 2 ? 2 * M_PI * (crossings[j] - 1) / (2 * (last[j] - first[j])) : 0;
    const bool ok = std::fabs(omega / std::sqrt(lambda) - 1) < 0.01;
    std::printf("joint %d: omega %.4f rad/s, sqrt(lambda) %.4f, %s\n", j + 1, omega, std::sqrt(lambda), ok ? "ok" : "FAIL");
    failed |= !ok;
  }
  std::printf("xstiff %s (MuJoCo %d)\n", VersionSeenFromC(), xstiff_mujoco_version());
  xstiff_detach(m, d);
  mj_deleteData(d);
  mj_deleteModel(m);
  return failed;
}
