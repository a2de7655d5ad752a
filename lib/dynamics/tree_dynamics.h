// M(q), h(q, q̇) = C(q, q̇)q̇ + g(q) and the site velocity on a KinematicTree, for any scalar
// type T: doubles, or a scalar that records them for automatic differentiation (the
// elastic-joint optimal control, ocp/expression_tape.h). Same conventions as MuJoCo
// (kinematic_tree.h); tests check every value against MuJoCo's mj_crb, mj_rne and mj_jacSite.
//
// Spatial vectors are in world coordinates about the world origin (Featherstone 2008, ch. 2):
// a motion is (ω, v₀), v₀ the velocity of the point at the origin; a force is (n₀, f).
//   dof axis      hinge s = (a, r × a) (axis a through anchor r), slide s = (0, a)
//   velocity      v_b = v_parent + Σ_joints s q̇          (no transforms: all in one frame)
//   bias acc.     c_b = c_parent + Σ_joints (v⁻ ×ₘ s) q̇,  c_0 = (0, −gravity)   (q̈ = 0)
//   force         f_b = I_b c_b + v_b ×* I_b v_b,  h_i = s_iᵀ Σ_{subtree} f       (RNEA)
//   mass matrix   M_ij = s_iᵀ I^c s_j, I^c the composite inertia of the deeper dof's body,
//                 plus the armature on the diagonal                                (CRBA)
// v⁻ is the velocity of the frame the axis is fixed in (the parent's, plus the joints of the
// same body before it).
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "dynamics/kinematic_tree.h"

namespace xstiff {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using VectorX = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <typename T>
using MatrixX = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

template <typename T>
struct Motion {  // (ω, v₀)
  Vector3<T> w = Vector3<T>::Zero();
  Vector3<T> v = Vector3<T>::Zero();
};

// the tree posed at q: body frames and dof axes in world coordinates
template <typename T>
struct TreePose {
  std::vector<Matrix3<T>> rot;      // per body
  std::vector<Vector3<T>> origin;   // per body, m
  std::vector<Motion<T>> axis;      // per dof, s
};

template <typename T>
Matrix3<T> Skew(const Vector3<T>& a) {
  Matrix3<T> s;
  s << T(0), -a.z(), a.y(), a.z(), T(0), -a.x(), -a.y(), a.x(), T(0);
  return s;
}

// Rot(axis, angle) by Rodrigues' formula, axis a unit vector of doubles
template <typename T>
Matrix3<T> AxisRotation(const Eigen::Vector3d& axis, const T& angle) {
  using std::cos;
  using std::sin;
  const Matrix3<T> k = Skew<double>(axis).cast<T>();
  return Matrix3<T>::Identity() + sin(angle) * k + (T(1) - cos(angle)) * (k * k);
}

// motion cross product v ×ₘ m
template <typename T>
Motion<T> CrossMotion(const Motion<T>& v, const Motion<T>& m) {
  return {v.w.cross(m.w), v.w.cross(m.v) + v.v.cross(m.w)};
}

template <typename T>
TreePose<T> PoseTree(const KinematicTree& tree, const T* q) {
  const int nb = static_cast<int>(tree.bodies.size());
  TreePose<T> pose;
  pose.rot.assign(nb, Matrix3<T>::Identity());
  pose.origin.assign(nb, Vector3<T>::Zero());
  pose.axis.resize(tree.n);
  for (int b = 1; b < nb; ++b) {
    const TreeBody& body = tree.bodies[b];
    Matrix3<T> R = pose.rot[body.parent] * body.rot.cast<T>();
    Vector3<T> o = pose.origin[body.parent] + pose.rot[body.parent] * body.pos.cast<T>();
    for (const TreeJoint& joint : body.joints) {
      const Vector3<T> axis = R * joint.axis.cast<T>();
      const Vector3<T> anchor = o + R * joint.anchor.cast<T>();
      const T angle = q[joint.dof] - T(joint.q_zero);
      Motion<T>& s = pose.axis[joint.dof];
      if (joint.hinge) {
        R = R * AxisRotation<T>(joint.axis, angle);
        o = anchor - R * joint.anchor.cast<T>();
        s.w = axis;
        s.v = anchor.cross(axis);
      } else {
        o = o + axis * angle;
        s.w.setZero();
        s.v = axis;
      }
    }
    pose.rot[b] = R;
    pose.origin[b] = o;
  }
  return pose;
}

// a spatial inertia about the world origin as mass m, first moment h = Σ m c and rotational
// inertia I₀ = Σ (I_c − m [c]×²): 13 numbers, summed over a subtree for the CRBA
template <typename T>
struct SpatialInertia {
  T mass = T(0);
  Vector3<T> moment = Vector3<T>::Zero();
  Matrix3<T> rotational = Matrix3<T>::Zero();

  // (n₀, f) = (I₀ ω + h × v₀,  m v₀ + ω × h)
  Motion<T> Apply(const Motion<T>& s) const {
    return {rotational * s.w + moment.cross(s.v), mass * s.v + s.w.cross(moment)};
  }
};

template <typename T>
SpatialInertia<T> BodyInertia(const KinematicTree& tree, const TreePose<T>& pose, int b) {
  const TreeBody& body = tree.bodies[b];
  const Vector3<T> c = pose.origin[b] + pose.rot[b] * body.com.cast<T>();
  const Matrix3<T> cx = Skew<T>(c);
  SpatialInertia<T> I;
  I.mass = T(body.mass);
  I.moment = I.mass * c;
  I.rotational = pose.rot[b] * body.inertia.cast<T>() * pose.rot[b].transpose() - I.mass * (cx * cx);
  return I;
}

// M(q) by the composite rigid body algorithm
template <typename T>
MatrixX<T> TreeMassMatrix(const KinematicTree& tree, const TreePose<T>& pose) {
  const int nb = static_cast<int>(tree.bodies.size());
  std::vector<SpatialInertia<T>> composite(nb);
  for (int b = nb - 1; b >= 1; --b) {  // children come after their parents
    const SpatialInertia<T> own = BodyInertia(tree, pose, b);
    SpatialInertia<T>& sum = composite[b];
    sum.mass += own.mass;
    sum.moment += own.moment;
    sum.rotational += own.rotational;
    SpatialInertia<T>& parent = composite[tree.bodies[b].parent];
    parent.mass += sum.mass;
    parent.moment += sum.moment;
    parent.rotational += sum.rotational;
  }
  MatrixX<T> M = MatrixX<T>::Zero(tree.n, tree.n);
  // typed T: an expression-template scalar's sum returned as auto would refer to destroyed temporaries
  auto dot = [](const Motion<T>& s, const Motion<T>& f) -> T { return s.w.dot(f.w) + s.v.dot(f.v); };
  for (int j = 0; j < tree.n; ++j) {
    const Motion<T> f = composite[tree.dof_body[j]].Apply(pose.axis[j]);
    M(j, j) = dot(pose.axis[j], f) + T(tree.armature[j]);
    for (int i = tree.dof_parent[j]; i >= 0; i = tree.dof_parent[i]) M(i, j) = M(j, i) = dot(pose.axis[i], f);
  }
  return M;
}

// body velocities and bias accelerations (q̈ = 0, gravity as a base acceleration)
template <typename T>
void TreeMotion(const KinematicTree& tree, const TreePose<T>& pose, const T* qd,
                std::vector<Motion<T>>& velocity, std::vector<Motion<T>>* bias) {
  const int nb = static_cast<int>(tree.bodies.size());
  velocity.assign(nb, Motion<T>());
  if (bias) {
    bias->assign(nb, Motion<T>());
    (*bias)[0].v = -tree.gravity.cast<T>();
  }
  for (int b = 1; b < nb; ++b) {
    const int p = tree.bodies[b].parent;
    Motion<T> v = velocity[p];
    Motion<T> c = bias ? (*bias)[p] : Motion<T>();
    for (const TreeJoint& joint : tree.bodies[b].joints) {
      const Motion<T>& s = pose.axis[joint.dof];
      if (bias) {
        const Motion<T> sdot = CrossMotion(v, s);
        c.w += sdot.w * qd[joint.dof];
        c.v += sdot.v * qd[joint.dof];
      }
      v.w += s.w * qd[joint.dof];
      v.v += s.v * qd[joint.dof];
    }
    velocity[b] = v;
    if (bias) (*bias)[b] = c;
  }
}

// h(q, q̇) = C(q, q̇)q̇ + g(q) by recursive Newton-Euler, MuJoCo's qfrc_bias
template <typename T>
VectorX<T> TreeBias(const KinematicTree& tree, const TreePose<T>& pose, const T* qd) {
  const int nb = static_cast<int>(tree.bodies.size());
  std::vector<Motion<T>> velocity, bias;
  TreeMotion(tree, pose, qd, velocity, &bias);
  std::vector<Motion<T>> force(nb);  // (n₀, f) in the Motion struct's two slots
  for (int b = 1; b < nb; ++b) {
    const SpatialInertia<T> inertia = BodyInertia(tree, pose, b);
    const Motion<T> Ia = inertia.Apply(bias[b]);
    const Motion<T> Iv = inertia.Apply(velocity[b]);
    const Motion<T>& v = velocity[b];
    force[b] = {Ia.w + v.w.cross(Iv.w) + v.v.cross(Iv.v), Ia.v + v.w.cross(Iv.v)};  // I a + v ×* I v
  }
  for (int b = nb - 1; b >= 1; --b) {
    const int p = tree.bodies[b].parent;
    if (p > 0) {
      force[p].w += force[b].w;
      force[p].v += force[b].v;
    }
  }
  VectorX<T> h(tree.n);
  for (int i = 0; i < tree.n; ++i) {
    const Motion<T>& f = force[tree.dof_body[i]];
    h[i] = pose.axis[i].w.dot(f.w) + pose.axis[i].v.dot(f.v);
  }
  return h;
}

// world velocity of the tree's site, v = J(q) q̇ (m/s)
template <typename T>
Vector3<T> TreeSiteVelocity(const KinematicTree& tree, const TreePose<T>& pose, const T* qd) {
  std::vector<Motion<T>> velocity;
  TreeMotion<T>(tree, pose, qd, velocity, nullptr);
  const int b = tree.site_body;
  const Vector3<T> p = pose.origin[b] + pose.rot[b] * tree.site_pos.cast<T>();
  return velocity[b].v + velocity[b].w.cross(p);
}

// x = A⁻¹ b for a symmetric positive definite A (M(q)), by LDLᵀ: plain arithmetic, so that
// it holds for dual numbers as for doubles
template <typename T>
VectorX<T> SolveSymmetric(MatrixX<T> A, VectorX<T> x) {
  const int n = static_cast<int>(A.rows());
  for (int j = 0; j < n; ++j) {  // A ← L (strictly lower) and D (diagonal)
    for (int k = 0; k < j; ++k) A(j, j) -= A(j, k) * A(j, k) * A(k, k);
    for (int i = j + 1; i < n; ++i) {
      for (int k = 0; k < j; ++k) A(i, j) -= A(i, k) * A(j, k) * A(k, k);
      A(i, j) /= A(j, j);
    }
  }
  for (int i = 0; i < n; ++i) for (int k = 0; k < i; ++k) x[i] -= A(i, k) * x[k];
  for (int i = 0; i < n; ++i) x[i] /= A(i, i);
  for (int i = n - 1; i >= 0; --i) for (int k = i + 1; k < n; ++k) x[i] -= A(k, i) * x[k];
  return x;
}

}  // namespace xstiff
