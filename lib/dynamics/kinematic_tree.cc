// Reading the kinematic tree out of mjModel (conventions: kinematic_tree.h).
#include "dynamics/kinematic_tree.h"

namespace xstiff {
namespace {

Eigen::Matrix3d QuatToMatrix(const mjtNum* quat) {
  mjtNum mat[9];
  mju_quat2Mat(mat, quat);
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(mat);
}

}  // namespace

KinematicTree ReadKinematicTree(const mjModel* m, int site, std::string* unsupported) {
  unsupported->clear();
  KinematicTree tree;
  tree.n = m->nv;
  tree.bodies.resize(m->nbody);
  tree.dof_body.assign(m->nv, 0);
  tree.dof_parent.assign(m->nv, -1);
  tree.armature = Eigen::Map<const Eigen::VectorXd>(m->dof_armature, m->nv);
  const bool gravity_on = !(m->opt.disableflags & mjDSBL_GRAVITY);
  tree.gravity = gravity_on ? Eigen::Vector3d(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2])
                            : Eigen::Vector3d::Zero();
  for (int b = 1; b < m->nbody; ++b) {
    TreeBody& body = tree.bodies[b];
    body.parent = m->body_parentid[b];
    body.pos = Eigen::Map<const Eigen::Vector3d>(m->body_pos + 3 * b);
    body.rot = QuatToMatrix(m->body_quat + 4 * b);
    body.mass = m->body_mass[b];
    body.com = Eigen::Map<const Eigen::Vector3d>(m->body_ipos + 3 * b);
    const Eigen::Matrix3d principal = QuatToMatrix(m->body_iquat + 4 * b);
    const Eigen::Vector3d diag = Eigen::Map<const Eigen::Vector3d>(m->body_inertia + 3 * b);
    body.inertia = principal * diag.asDiagonal() * principal.transpose();
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      const int type = m->jnt_type[j];
      if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
        *unsupported = "joint " + std::to_string(j) + " is a ball or free joint";
        return tree;
      }
      TreeJoint joint;
      joint.hinge = type == mjJNT_HINGE;
      joint.dof = m->jnt_dofadr[j];
      joint.axis = Eigen::Map<const Eigen::Vector3d>(m->jnt_axis + 3 * j);
      joint.anchor = Eigen::Map<const Eigen::Vector3d>(m->jnt_pos + 3 * j);
      joint.q_zero = m->qpos0[m->jnt_qposadr[j]];
      body.joints.push_back(joint);
      tree.dof_body[joint.dof] = b;
      tree.dof_parent[joint.dof] = m->dof_parentid[joint.dof];
    }
  }
  if (site >= 0) {
    tree.site_body = m->site_bodyid[site];
    tree.site_pos = Eigen::Map<const Eigen::Vector3d>(m->site_pos + 3 * site);
  }
  return tree;
}

}  // namespace xstiff
