#include "stiffness/bias_cancellation.h"

namespace xstiff {

BiasCancellation::BiasCancellation(const mjModel* m)
    : gravity_on_(!(m->opt.disableflags & mjDSBL_GRAVITY) && mju_norm3(m->opt.gravity) > 0),
      bias_(m->nv),
      jac_(3 * m->nv) {}

void BiasCancellation::Add(const mjModel* m, mjData* d) {
  const int nv = m->nv;
  // RNE without acceleration: C q̇ + g (cvel and cdof_dot are current: mj_comVel ran before)
  mj_rne(m, d, 0, bias_.data());
  if (gravity_on_) {
    // keep gravity: g(q) = −Σ_b m_b J_b(x_com,b)ᵀ gravity
    for (int b = 1; b < m->nbody; ++b) {
      mj_jac(m, d, jac_.data(), nullptr, d->xipos + 3 * b, b);
      for (int i = 0; i < nv; ++i) {
        double g = 0;
        for (int k = 0; k < 3; ++k) g += jac_[k * nv + i] * m->opt.gravity[k];
        bias_[i] += m->body_mass[b] * g;
      }
    }
  }
  for (int i = 0; i < nv; ++i) d->qfrc_passive[i] += bias_[i];
}

}  // namespace xstiff
