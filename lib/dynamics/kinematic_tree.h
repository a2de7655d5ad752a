// The kinematic tree of a hinge/slide MJCF model as plain numbers, read once from mjModel,
// so that tree_dynamics.h can evaluate M(q), h(q, q̇) and site kinematics for any scalar
// type (doubles, or dual numbers for exact derivatives) with MuJoCo's own conventions:
//
//   body frame   R_b = R_parent · R(body_quat),  o_b = o_parent + R_parent · body_pos
//   each joint   axis_w = R_b · axis, anchor_w = o_b + R_b · jnt_pos (R_b as updated so far)
//                hinge: R_b ← R_b · Rot(axis, q − qpos0),  o_b ← anchor_w − R_b · jnt_pos
//                slide: o_b ← o_b + axis_w (q − qpos0)
//   inertia      centre o_b + R_b · body_ipos, principal axes R_b · R(body_iquat)
//
// (MuJoCo's mj_kinematics and mj_comPos; armature adds to M's diagonal as in mj_crb.)
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

namespace xstiff {

struct TreeJoint {
  bool hinge = true;          // else slide
  int dof = 0;                // index into q, q̇
  Eigen::Vector3d axis;       // unit, body frame
  Eigen::Vector3d anchor;     // m, body frame (jnt_pos)
  double q_zero = 0;          // qpos0: the joint value of the frame as written in the MJCF
};

struct TreeBody {
  int parent = 0;             // 0 = world; parents come before children
  Eigen::Vector3d pos;        // m, in the parent frame
  Eigen::Matrix3d rot;        // in the parent frame
  std::vector<TreeJoint> joints;
  double mass = 0;            // kg
  Eigen::Vector3d com;        // m, body frame (body_ipos)
  Eigen::Matrix3d inertia;    // kg·m², about the centre of mass, body frame
};

struct KinematicTree {
  std::vector<TreeBody> bodies;  // index = MuJoCo body id; bodies[0] is the world
  std::vector<int> dof_body;     // body of each dof
  std::vector<int> dof_parent;   // parent dof (-1 at a root), MuJoCo's dof_parentid
  Eigen::VectorXd armature;      // kg·m² (or kg), added to M's diagonal
  Eigen::Vector3d gravity;       // m/s², zero when the model disables gravity
  int site_body = 0;             // the end-effector site: its body and position in it
  Eigen::Vector3d site_pos = Eigen::Vector3d::Zero();
  int n = 0;                     // dofs
};

// the tree of m (site < 0: no site). *unsupported is left empty, or says why the tree cannot
// stand for m (a ball or free joint); the caller then keeps finite differences
KinematicTree ReadKinematicTree(const mjModel* m, int site, std::string* unsupported);

}  // namespace xstiff
