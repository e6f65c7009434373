// Bodies and joints from data, the joint-angle readout, and the PD servos (ODE motor rows).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "internal.h"
#include "simulation.h"

namespace airtime {
using namespace internal;

int Simulation::addBody() {
  if (!world_) return fail("sim_begin was not called");
  if (finalized_) return fail("the scene is finalized");
  if (bodies_.size() >= SIM_MAX_BODIES) return fail("too many bodies");
  Body body;
  BodyDef& d = body.def;
  d.shape = static_cast<int>(io[0]);
  d.dims[0] = io[1];
  d.dims[1] = io[2];
  d.dims[2] = io[3];
  d.mass = io[4];
  d.inertia = {io[5], io[6], io[7]};
  d.zeroPos = {io[8], io[9], io[10]};
  d.collides = io[11] != 0;
  d.cdNormal = io[12];
  d.cdAxial = io[13];
  d.material = static_cast<int>(io[14]);
  if (d.material < -1 || d.material >= SIM_MAX_MATERIALS) return fail("body material out of range");
  const Quat q0{io[18], io[15], io[16], io[17]};  // io order x y z w
  const double qlen = std::sqrt(q0.w * q0.w + q0.x * q0.x + q0.y * q0.y + q0.z * q0.z);
  if (!(std::fabs(qlen - 1) < 1e-6)) return fail("a body's zero-pose rotation must be a unit quaternion");
  d.rotated = !(q0.w == 1 && q0.x == 0 && q0.y == 0 && q0.z == 0);
  d.sidecut = io[19];
  if (!(d.sidecut >= 0)) return fail("a sidecut radius must not be negative");
  d.zeroRot = d.rotated ? q0 : Quat{};
  if (!(d.mass > 0) || !(d.inertia.x > 0 && d.inertia.y > 0 && d.inertia.z > 0))
    return fail("body mass and inertia must be positive");

  body.id = dBodyCreate(world_);
  dMass m;
  dMassSetZero(&m);
  dMassSetParameters(&m, d.mass, 0, 0, 0, d.inertia.x, d.inertia.y, d.inertia.z, 0, 0, 0);
  dBodySetMass(body.id, &m);
  dBodySetPosition(body.id, d.zeroPos.x, d.zeroPos.y, d.zeroPos.z);
  if (d.rotated) {
    const dQuaternion q = {d.zeroRot.w, d.zeroRot.x, d.zeroRot.y, d.zeroRot.z};
    dBodySetQuaternion(body.id, q);
  }

  const double pi = 3.14159265358979323846;
  switch (d.shape) {
    case SIM_SHAPE_CAPSULE: {
      const double r = d.dims[0], len = d.dims[1];
      if (!(r > 0 && len >= 0)) return fail("capsule radius must be positive");
      body.geom = dCreateCapsule(space_, r, len);
      // ODE capsules lie along their local Z; ours lie along the body's local Y.
      dMatrix3 R;
      dRFromAxisAndAngle(R, 1, 0, 0, pi / 2);
      dGeomSetBody(body.geom, body.id);
      dGeomSetOffsetRotation(body.geom, R);
      body.localAxis = {0, 1, 0};
      body.halfSpan = 0.5 * len + r;
      body.radius = r;
      body.volume = pi * r * r * len + 4.0 / 3.0 * pi * r * r * r;
      break;
    }
    case SIM_SHAPE_BOX: {
      const double sx = d.dims[0], sy = d.dims[1], sz = d.dims[2];
      if (!(sx > 0 && sy > 0 && sz > 0)) return fail("box sides must be positive");
      body.geom = dCreateBox(space_, sx, sy, sz);
      dGeomSetBody(body.geom, body.id);
      const Vec3 sides{sx, sy, sz};
      const int longAxis = principalAxis(sides);
      body.localAxis = {longAxis == 0 ? 1.0 : 0.0, longAxis == 1 ? 1.0 : 0.0, longAxis == 2 ? 1.0 : 0.0};
      const double longSide = component(sides, longAxis);
      body.halfSpan = 0.5 * longSide;
      body.radius = 0.25 * (sx + sy + sz - longSide);  // mean half-width of the other two sides
      body.volume = sx * sy * sz;
      break;
    }
    case SIM_SHAPE_SPHERE: {
      const double r = d.dims[0];
      if (!(r > 0)) return fail("sphere radius must be positive");
      body.geom = dCreateSphere(space_, r);
      dGeomSetBody(body.geom, body.id);
      body.localAxis = {0, 1, 0};
      body.halfSpan = r;
      body.radius = r;
      body.volume = 4.0 / 3.0 * pi * r * r * r;
      break;
    }
    default:
      return fail("unknown shape kind");
  }
  // ODE pairs two geoms when either one's collide bits meet the other's category, so a body that
  // touches nothing must show no category either (the statics collide with the character's).
  dGeomSetCategoryBits(body.geom, d.collides ? kCharacterCategory : 0);
  dGeomSetCollideBits(body.geom, d.collides ? kStaticCategory : 0);
  dGeomSetData(body.geom, reinterpret_cast<void*>(static_cast<intptr_t>(bodies_.size())));
  bodies_.push_back(body);
  return static_cast<int>(bodies_.size()) - 1;
}

int Simulation::addJoint() {
  if (!world_ || finalized_) return fail("joints must be added between sim_begin and sim_finalize");
  Joint j;
  j.kind = static_cast<int>(io[0]);
  j.parent = static_cast<int>(io[1]);
  j.child = static_cast<int>(io[2]);
  j.anchor = {io[3], io[4], io[5]};
  j.dofCount = static_cast<int>(io[6]);
  const int nb = static_cast<int>(bodies_.size());
  if (j.parent < 0 || j.parent >= nb || j.child < 0 || j.child >= nb || j.parent == j.child)
    return fail("joint bodies out of range");
  if (j.kind < 0 || j.kind > SIM_JOINT_FIXED) return fail("unknown joint kind");
  if (j.kind == SIM_JOINT_FIXED) {
    if (j.dofCount != 0) return fail("a fixed joint has no dofs");
    // Welded as the bodies stand now (the zero pose); no servo, no angles, nothing in snapshots.
    const dJointID weld = dJointCreateFixed(world_, nullptr);
    dJointAttach(weld, bodies_[j.child].id, bodies_[j.parent].id);
    dJointSetFixed(weld);
    fixedJoints_.push_back(weld);
    fixedPairs_.push_back({j.parent, j.child});
    return static_cast<int>(dofs_.size());
  }
  const int expected = j.kind == SIM_JOINT_BALL ? 3 : (j.kind == SIM_JOINT_UNIVERSAL ? 2 : 1);
  if (j.dofCount != expected) return fail("wrong dof count for the joint kind");
  if (dofs_.size() + j.dofCount > SIM_MAX_DOFS) return fail("too many dofs");
  j.firstDof = static_cast<int>(dofs_.size());
  for (int i = 0; i < j.dofCount; ++i) {
    const double* p = io + 7 + 7 * i;
    Dof dof;
    dof.axis = {p[0], p[1], p[2]};
    dof.lo = p[3];
    dof.hi = p[4];
    dof.kp = p[5];
    dof.kd = p[6];
    dof.childAxis = principalAxis(dof.axis);
    if (std::fabs(std::fabs(component(dof.axis, dof.childAxis)) - 1) > 1e-9)
      return fail("dof axes must be unit body axes (+-x, +-y or +-z)");
    if (!(dof.lo <= dof.hi)) return fail("dof range lo > hi");
    dofs_.push_back(dof);
  }
  j.torqueLimit = io[7 + 7 * j.dofCount];

  // Bodies are still in the zero pose. The dof axes are the child's body axes; a child rotated at
  // rest has them turned into the world for ODE (`world` below), and its angles are measured from
  // the rest orientation. ODE's hinge and universal angles measure body1 against body2 with the
  // sign flipped; attaching the child as body1 makes ODE's angles and stops use this file's sign
  // convention (and they read 0 in the zero pose, where ODE records the joint).
  const dBodyID child = bodies_[j.child].id, parent = bodies_[j.parent].id;
  const BodyDef& pd = bodies_[j.parent].def;
  const BodyDef& cd = bodies_[j.child].def;
  j.hasRest = pd.rotated || cd.rotated;
  if (j.hasRest) j.rest = conjugate(pd.zeroRot) * cd.zeroRot;
  Dof* d = &dofs_[j.firstDof];
  const auto world = [&cd](Vec3 a) { return cd.rotated ? rotate(cd.zeroRot, a) : a; };
  Vec3 axes[3];
  for (int i = 0; i < j.dofCount; ++i) axes[i] = world(d[i].axis);
  switch (j.kind) {
    case SIM_JOINT_BALL:
      j.id = dJointCreateBall(world_, nullptr);
      dJointAttach(j.id, child, parent);
      dJointSetBallAnchor(j.id, j.anchor.x, j.anchor.y, j.anchor.z);
      break;
    case SIM_JOINT_HINGE:
      j.id = dJointCreateHinge(world_, nullptr);
      dJointAttach(j.id, child, parent);
      dJointSetHingeAnchor(j.id, j.anchor.x, j.anchor.y, j.anchor.z);
      dJointSetHingeAxis(j.id, axes[0].x, axes[0].y, axes[0].z);
      dJointSetHingeParam(j.id, dParamLoStop, d[0].lo);
      dJointSetHingeParam(j.id, dParamHiStop, d[0].hi);
      break;
    case SIM_JOINT_UNIVERSAL:
      // Axis 1 is fixed in body1 (the child) and axis 2 in body2 (the parent): dof 0 is the
      // parent-side axis, dof 1 the child-side axis.
      j.id = dJointCreateUniversal(world_, nullptr);
      dJointAttach(j.id, child, parent);
      dJointSetUniversalAnchor(j.id, j.anchor.x, j.anchor.y, j.anchor.z);
      dJointSetUniversalAxis1(j.id, axes[1].x, axes[1].y, axes[1].z);
      dJointSetUniversalAxis2(j.id, axes[0].x, axes[0].y, axes[0].z);
      break;
  }
  // The servo: one user-mode AMotor row per dof about the dof's body axis of the child (body1).
  j.motor = dJointCreateAMotor(world_, nullptr);
  dJointAttach(j.motor, child, parent);
  dJointSetAMotorMode(j.motor, dAMotorUser);
  dJointSetAMotorNumAxes(j.motor, j.dofCount);
  for (int i = 0; i < j.dofCount; ++i) {
    const Vec3 a = world(d[i].axis * component(d[i].axis, d[i].childAxis));  // the positive body axis
    dJointSetAMotorAxis(j.motor, i, 1, a.x, a.y, a.z);
  }
  joints_.push_back(j);
  return j.firstDof;
}

int Simulation::setSelfCollision() {
  if (!world_ || finalized_) return fail("self-collision must be set between sim_begin and sim_finalize");
  SelfCollisionConfig c;
  c.enabled = true;
  c.mu = io[0];
  c.softErp = io[1];
  c.softCfm = io[2];
  if (!(c.mu >= 0) || !(c.softErp >= 0 && c.softErp <= 1) || !(c.softCfm >= 0)) return fail("bad self-collision parameters");
  self_ = c;
  return 0;
}

int Simulation::setTargets() {
  if (!finalized_) return fail("sim_finalize was not called");
  const double duration = io[0];
  if (!(duration >= 0)) return fail("interpolation duration must be >= 0");
  for (size_t i = 0; i < dofs_.size(); ++i) {
    const double target = io[1 + i];
    if (std::isnan(target)) continue;
    Dof& d = dofs_[i];
    d.from = d.current();
    d.to = target;
    d.elapsed = 0;
    d.duration = duration;
  }
  return 0;
}

int Simulation::setGainScale() {
  if (!finalized_) return fail("sim_finalize was not called");
  for (size_t i = 0; i < dofs_.size(); ++i)
    if (!std::isnan(io[i])) dofs_[i].gainScale = io[i];
  return 0;
}

// Joint angles in the dof order: hinge, the rotation about its axis; ball and universal, the
// intrinsic Tait-Bryan decomposition of the child's rotation relative to the parent.
void Simulation::jointAngles(const Joint& j, double* out) const {
  const Quat rel = relativeToRest(j);
  const Dof* d = &dofs_[j.firstDof];
  if (j.kind == SIM_JOINT_HINGE) {
    Quat r = rel;
    if (r.w < 0) r = {-r.w, -r.x, -r.y, -r.z};
    out[0] = 2 * std::atan2(dot({r.x, r.y, r.z}, d[0].axis), r.w);
    return;
  }
  const Vec3 a0 = d[0].axis, a1 = d[1].axis;
  Vec3 a2 = j.kind == SIM_JOINT_BALL ? d[2].axis : cross(a0, a1);
  const double handed = dot(cross(a0, a1), a2) >= 0 ? 1.0 : -1.0;
  a2 = a2 * handed;
  double R[3][3];
  quatToMatrix(rel, R);
  const Vec3 basis[3] = {a0, a1, a2};
  double Rp[3][3];  // R expressed in the dof basis: Rp = M R M^T with rows of M = basis
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double s = 0;
      for (int k = 0; k < 3; ++k) {
        const Vec3 rk{R[k][0], R[k][1], R[k][2]};
        s += component(basis[r], k) * dot(rk, basis[c]);
      }
      Rp[r][c] = s;
    }
  out[0] = std::atan2(-Rp[1][2], Rp[2][2]);
  out[1] = std::asin(std::max(-1.0, std::min(1.0, Rp[0][2])));
  if (j.kind != SIM_JOINT_BALL) {
    out[0] = nearestInRange(out[0], d[0].lo, d[0].hi);
    out[1] = nearestInRange(out[1], d[1].lo, d[1].hi);
    return;
  }
  out[2] = handed * std::atan2(-Rp[0][1], Rp[0][0]);
  // Every rotation has two such decompositions, (a, b, c) and (a + pi, pi - b, c + pi), and each
  // angle is only known modulo 2 pi. The readout is the one that lies in (or nearest to) the dof
  // ranges: an arm raised overhead to flex 190 degrees reads 190, not -170 (a phantom limit).
  const double pi = 3.14159265358979323846;
  double other[3] = {out[0] + pi, pi - out[1], out[2] + pi};
  double violation[2] = {0, 0};
  for (int i = 0; i < 3; ++i) {
    out[i] = nearestInRange(out[i], d[i].lo, d[i].hi);
    other[i] = nearestInRange(other[i], d[i].lo, d[i].hi);
    violation[0] += rangeViolation(out[i], d[i].lo, d[i].hi);
    violation[1] += rangeViolation(other[i], d[i].lo, d[i].hi);
  }
  if (violation[1] < violation[0])
    for (int i = 0; i < 3; ++i) out[i] = other[i];
}

// PD servos as ODE motor rows: each dof is a velocity constraint with target (kp/kd) * error and
// constraint force mixing 1/kd, which ODE solves as the torque kp * error - kd * rate, bounded by
// the torque limit. The damping is thereby implicit (solved with the step), so a light foot or a
// forearm's twist axis stays stable at a 1 ms step with the damping a standing body needs.
void Simulation::applyJointServos() {
  const double ankleOffset = balance_.configured ? balanceOffset() : 0;
  static const int kVel[3] = {dParamVel, dParamVel2, dParamVel3};
  static const int kCfm[3] = {dParamCFM, dParamCFM2, dParamCFM3};
  static const int kFmax[3] = {dParamFMax, dParamFMax2, dParamFMax3};
  double angles[3];
  for (const Joint& j : joints_) {
    const Quat rel = relativeToRest(j);
    // Target orientation from the interpolated dof angles, composed in dof order.
    Quat target;
    for (int i = 0; i < j.dofCount; ++i) {
      const int di = j.firstDof + i;
      double angle = dofs_[di].current();
      if (!drives_.empty()) angle += channelDofOffset_[di];  // only then: a +0.0 could flip a zero's sign
      if (di == balance_.ankleDofL || di == balance_.ankleDofR) angle += ankleOffset;
      angle = std::max(dofs_[di].lo, std::min(dofs_[di].hi, angle));
      target = target * axisAngle(dofs_[di].axis, angle);
    }
    // Error in the child's frame, where each dof's gains act on its own body axis (so a light
    // twist axis can have small gains beside a heavy swing axis).
    const Vec3 err = rotationVector(conjugate(rel) * target);
    double spring[3] = {0, 0, 0};
    for (int i = 0; i < j.dofCount; ++i) {
      const Dof& d = dofs_[j.firstDof + i];
      spring[i] = d.kp * component(err, d.childAxis);
    }
    if (j.kind == SIM_JOINT_BALL) {
      // Ball joints have no ODE stops: a stiff spring pushes back beyond the range, away from the
      // Euler decomposition's singularity only.
      jointAngles(j, angles);
      if (std::fabs(std::cos(angles[1])) > 0.17)  // 10 degrees from the singularity
        for (int i = 0; i < 3; ++i) {
          const Dof& d = dofs_[j.firstDof + i];
          const double over = angles[i] > d.hi ? angles[i] - d.hi : (angles[i] < d.lo ? angles[i] - d.lo : 0);
          spring[i] -= component(d.axis, d.childAxis) * kLimitStiffness * over;
        }
    }
    for (int i = 0; i < j.dofCount; ++i) {
      const Dof& d = dofs_[j.firstDof + i];
      const double kd = d.kd * d.gainScale;
      if (!(kd > 0)) {
        dJointSetAMotorParam(j.motor, kFmax[i], 0);
        continue;
      }
      dJointSetAMotorParam(j.motor, kVel[i], d.gainScale * spring[i] / kd);
      dJointSetAMotorParam(j.motor, kCfm[i], 1.0 / kd);
      dJointSetAMotorParam(j.motor, kFmax[i], j.torqueLimit);
    }
  }
}

}  // namespace airtime
