// Controllers beside the servos: balance, the stabilizer, grips, and continuous control channels.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "internal.h"
#include "simulation.h"

// ODE's ball joint layout: a grip engages by writing its anchors, exact to the bit.
#include "objects.h"
#include "joints/ball.h"

namespace airtime {
using namespace internal;

int Simulation::setBalanceConfig() {
  if (!world_ || finalized_) return fail("balance must be configured between sim_begin and sim_finalize");
  BalanceConfig c;
  c.configured = true;
  c.ankleDofL = static_cast<int>(io[0]);
  c.ankleDofR = static_cast<int>(io[1]);
  c.kp = io[2];
  c.kd = io[3];
  c.maxOffset = io[4];
  c.headingBody = static_cast<int>(io[5]);
  c.supportL = static_cast<int>(io[6]);
  c.supportR = static_cast<int>(io[7]);
  c.inHeadingPlane = io[8] != 0;
  const int nd = static_cast<int>(dofs_.size()), nb = static_cast<int>(bodies_.size());
  if (c.ankleDofL < 0 || c.ankleDofL >= nd || c.ankleDofR < 0 || c.ankleDofR >= nd)
    return fail("balance ankle dof out of range");
  for (int b : {c.headingBody, c.supportL, c.supportR})
    if (b < 0 || b >= nb) return fail("balance body index out of range");
  balance_ = c;
  return 0;
}

int Simulation::setStabilizer() {
  if (!world_ || finalized_) return fail("the stabilizer must be set between sim_begin and sim_finalize");
  const int nb = static_cast<int>(bodies_.size());
  StabilizerConfig c;
  c.configured = true;
  c.kind = static_cast<int>(io[0]);
  c.body = static_cast<int>(io[1]);
  c.kp = io[2];
  c.kd = io[3];
  c.bound = io[4];
  c.onAtReset = io[5] != 0;
  if (c.kind != SIM_STABILIZER_UPRIGHT && c.kind != SIM_STABILIZER_LEAN) return fail("stabilizer: unknown kind");
  if (c.body < 0 || c.body >= nb) return fail("stabilizer: body out of range");
  if (!(c.kp >= 0 && c.kd >= 0 && c.bound > 0)) return fail("stabilizer: gains must not be negative and the bound positive");
  if (c.kind == SIM_STABILIZER_LEAN) {
    c.footL = static_cast<int>(io[6]);
    c.footR = static_cast<int>(io[7]);
    c.board = static_cast<int>(io[8]);
    c.boardAxis = {io[9], io[10], io[11]};
    c.apparent = io[12] != 0;
    c.followBalance = io[13] != 0;
    if (c.followBalance && !balance_.configured) return fail("stabilizer: following the balance target needs the character's balance controller (set it first)");
    for (int b : {c.footL, c.footR, c.board})
      if (b < 0 || b >= nb) return fail("stabilizer: ankle or board body out of range");
    if (c.footL == c.footR) return fail("stabilizer: the two ankles must be two bodies");
    if (std::fabs(length(c.boardAxis) - 1) > 1e-6) return fail("stabilizer: the board axis must be a unit vector");
    // Each ankle is the anchor of the joint that hangs the foot from its parent, fixed in the foot.
    for (int side = 0; side < 2; ++side) {
      const int foot = side == 0 ? c.footL : c.footR;
      const Joint* j = nullptr;
      for (const Joint& k : joints_)
        if (k.child == foot && k.parent >= 0) j = &k;
      if (!j) return fail("stabilizer: an ankle body has no joint to a parent");
      const BodyDef& d = bodies_[foot].def;
      (side == 0 ? c.ankleL : c.ankleR) = rotateInverse(d.zeroRot, j->anchor - d.zeroPos);
    }
  }
  stabilizer_ = c;
  return 0;
}

int Simulation::enableStabilizer(int on) {
  if (!finalized_) return fail("sim_finalize was not called");
  if (on && !stabilizer_.configured) return fail("the scene has no stabilizer");
  ctl_.stabilizerOn = on ? 1 : 0;
  return 0;
}

void Simulation::applyUprightTorque() {
  const Body& b = bodies_[stabilizer_.body];
  const Vec3 up = rotate(bodyQuat(stabilizer_.body), {0, 1, 0});
  const Vec3 world{0, 1, 0};
  const Vec3 axis = cross(up, world);
  const double s = length(axis), c = dot(up, world);
  const double angle = std::atan2(s, c);
  const Vec3 w = toVec(dBodyGetAngularVel(b.id));
  const Vec3 tilt = w - world * dot(w, world);  // yaw is the rider's, not the stabilizer's
  Vec3 torque = (s > 1e-12 ? axis * (stabilizer_.kp * angle / s) : Vec3{}) - tilt * stabilizer_.kd;
  const double mag = length(torque);
  if (mag > stabilizer_.bound) torque = torque * (stabilizer_.bound / mag);
  dBodyAddTorque(b.id, torque.x, torque.y, torque.z);
  stabilizerOut_[0] = torque.x, stabilizerOut_[1] = torque.y, stabilizerOut_[2] = torque.z;
  stabilizerOut_[SIM_STABILIZER_LEAN_ANGLE] = angle;
  stabilizerOut_[SIM_STABILIZER_ACTIVE] = 1;
}

// The whole character's centre of mass and its velocity; returns the total mass.
double Simulation::centreOfMass(Vec3& com, Vec3& vel) const {
  double mass = 0;
  com = vel = Vec3{};
  for (const Body& b : bodies_) {
    mass += b.def.mass;
    com = com + toVec(dBodyGetPosition(b.id)) * b.def.mass;
    vel = vel + toVec(dBodyGetLinearVel(b.id)) * b.def.mass;
  }
  com = com * (1.0 / mass);
  vel = vel * (1.0 / mass);
  return mass;
}

// The centre of mass's acceleration, low-passed with a 50 ms time constant (a step's difference
// of velocities alone is all contact noise): every step, so it is current at touchdown. The
// stabilizer's own push is taken out: left in, it would tilt the vertical it pushes toward.
void Simulation::trackComAcceleration() {
  Vec3 com, vel;
  const double mass = centreOfMass(com, vel);
  double* v0 = ctl_.comVelocity;
  double* a = ctl_.comAcceleration;
  const double k = dt_ / (0.05 + dt_);
  const double* f = ctl_.stabilizerForce;
  if (ctl_.steps > 0) {
    a[0] += ((vel.x - v0[0]) / dt_ - f[0] / mass - a[0]) * k;
    a[1] += ((vel.y - v0[1]) / dt_ - f[1] / mass - a[1]) * k;
    a[2] += ((vel.z - v0[2]) / dt_ - f[2] / mass - a[2]) * k;
  }
  v0[0] = vel.x, v0[1] = vel.y, v0[2] = vel.z;
}

// Called after collision, so "the board touches" is this step's contact, not the last one's.
void Simulation::applyLeanForce() {
  const StabilizerConfig& c = stabilizer_;
  double* out = stabilizerOut_;
  out[0] = out[1] = out[2] = out[SIM_STABILIZER_LEAN_ANGLE] = out[SIM_STABILIZER_ACTIVE] = 0;
  std::fill(std::begin(ctl_.stabilizerForce), std::end(ctl_.stabilizerForce), 0.0);
  Vec3 com, vel;
  centreOfMass(com, vel);
  dVector3 pl, pr, vl, vr;
  const dBodyID fl = bodies_[c.footL].id, fr = bodies_[c.footR].id;
  dBodyGetRelPointPos(fl, c.ankleL.x, c.ankleL.y, c.ankleL.z, pl);
  dBodyGetRelPointPos(fr, c.ankleR.x, c.ankleR.y, c.ankleR.z, pr);
  dBodyGetRelPointVel(fl, c.ankleL.x, c.ankleL.y, c.ankleL.z, vl);
  dBodyGetRelPointVel(fr, c.ankleR.x, c.ankleR.y, c.ankleR.z, vr);
  const Vec3 left = toVec(pl), right = toVec(pr);
  // The vertical: world up, or the apparent one (what a rider on a pipe's wall or in a carve
  // balances against: gravity less his acceleration), world up again when that is too weak to
  // stand against (in the air, just after it).
  Vec3 vertical{0, 1, 0};
  if (c.apparent) {
    const double* a = ctl_.comAcceleration;
    const Vec3 apparent{a[0], a[1] - gravityY_, a[2]};
    const double alen = length(apparent);
    if (alen > 0.3 * std::fabs(gravityY_)) vertical = apparent * (1.0 / alen);
  }
  // The normal of the vertical plane through both ankles: across the ankle line.
  Vec3 normal = cross(right - left, vertical);
  const double nlen = length(normal);
  const Vec3 up = com - (left + right) * 0.5;
  const double ulen = length(up);
  if (nlen < 1e-6 || ulen < 1e-6) return;  // ankles one above the other: no plane to lean from
  normal = normal * (1.0 / nlen);
  double offset = dot(up, normal) / ulen;
  const double lean = std::asin(std::max(-1.0, std::min(1.0, offset)));
  out[SIM_STABILIZER_LEAN_ANGLE] = lean;
  if (edgeCaught_) return;  // a dug-in edge throws the rider: not propped up while it lasts
  // Following the balance target: the rider is held leaning toward it (the toes or the heels), so
  // the ankles can put the board on an edge instead of the force holding the centre of mass
  // over the ankles.
  double target = 0;
  if (c.followBalance && ctl_.balanceEnabled) {
    Vec3 toes = rotate(bodyQuat(balance_.headingBody), {0, 0, 1});
    const double side = dot(toes, normal) >= 0 ? 1.0 : -1.0;
    const double forward = drives_.empty() ? ctl_.balanceForward : ctl_.balanceForward + channelBalanceForward_;
    target = std::asin(std::max(-1.0, std::min(1.0, side * forward / ulen)));
  }
  if (!bodies_[c.board].touching) return;
  // The lean's rate from the centre of mass moving across the plane relative to the ankles (the
  // plane's own turning is left out: it is the rider's yaw, not his lean).
  const double rate = dot(vel - (toVec(vl) + toVec(vr)) * 0.5, normal) / ulen;
  Vec3 force = normal * -(c.kp * (lean - target) + c.kd * rate);
  const Vec3 along = rotate(bodyQuat(c.board), c.boardAxis);
  force = force - along * dot(force, along);  // never along the board
  const double mag = length(force);
  if (mag > c.bound) force = force * (c.bound / mag);
  dBodyAddForce(bodies_[c.body].id, force.x, force.y, force.z);
  out[0] = force.x, out[1] = force.y, out[2] = force.z;
  ctl_.stabilizerForce[0] = force.x, ctl_.stabilizerForce[1] = force.y, ctl_.stabilizerForce[2] = force.z;
  out[SIM_STABILIZER_ACTIVE] = 1;
}

int Simulation::addGrip() {
  if (!world_ || finalized_) return fail("grips must be added between sim_begin and sim_finalize");
  if (grips_.size() >= SIM_MAX_GRIPS) return fail("too many grips");
  const int nb = static_cast<int>(bodies_.size());
  Grip g;
  g.bodyA = static_cast<int>(io[0]);
  g.pointA = {io[1], io[2], io[3]};
  g.bodyB = static_cast<int>(io[4]);
  g.pointB = {io[5], io[6], io[7]};
  g.reach = io[8];
  if (g.bodyA < 0 || g.bodyA >= nb || g.bodyB < 0 || g.bodyB >= nb || g.bodyA == g.bodyB) return fail("grip bodies out of range");
  if (!(g.reach > 0)) return fail("grip reach must be positive");
  g.joint = dJointCreateBall(world_, nullptr);
  dJointAttach(g.joint, bodies_[g.bodyA].id, bodies_[g.bodyB].id);
  dJointDisable(g.joint);
  grips_.push_back(g);
  return static_cast<int>(grips_.size()) - 1;
}

int Simulation::addChannelDrive() {
  if (!world_ || finalized_) return fail("channel drives must be added between sim_begin and sim_finalize");
  if (drives_.size() >= SIM_MAX_CHANNEL_DRIVES) return fail("too many channel drives");
  ChannelDrive d;
  d.channel = static_cast<int>(io[0]);
  d.kind = static_cast<int>(io[1]);
  d.dof = static_cast<int>(io[2]);
  d.gainUp = io[3];
  d.gainDown = io[4];
  if (d.channel < 0 || d.channel >= SIM_MAX_CHANNELS) return fail("channel out of range");
  if (d.kind != SIM_CHANNEL_DRIVE_DOF && d.kind != SIM_CHANNEL_DRIVE_BALANCE_FORWARD) return fail("unknown channel drive kind");
  if (d.kind == SIM_CHANNEL_DRIVE_DOF && (d.dof < 0 || d.dof >= static_cast<int>(dofs_.size())))
    return fail("channel drive dof out of range");
  if (!std::isfinite(d.gainUp) || !std::isfinite(d.gainDown)) return fail("channel drive gains must be numbers");
  drives_.push_back(d);
  return static_cast<int>(drives_.size()) - 1;
}

int Simulation::setChannels() {
  if (!finalized_) return fail("sim_finalize was not called");
  for (int i = 0; i < SIM_MAX_CHANNELS; ++i) {
    if (std::isnan(io[i])) continue;
    if (!std::isfinite(io[i])) return fail("channel " + std::to_string(i) + " is not a finite number");
    channels_[i] = io[i];
  }
  applyChannels();
  return 0;
}

void Simulation::applyChannels() {
  std::fill(channelDofOffset_.begin(), channelDofOffset_.end(), 0.0);
  channelBalanceForward_ = 0;
  for (const ChannelDrive& d : drives_) {
    const double v = channels_[d.channel];
    const double offset = v * (v > 0 ? d.gainUp : d.gainDown);
    if (d.kind == SIM_CHANNEL_DRIVE_DOF) channelDofOffset_[d.dof] += offset;
    else channelBalanceForward_ += offset;
  }
}

int Simulation::setBalance() {
  if (!finalized_) return fail("sim_finalize was not called");
  if (io[0] != 0 && !balance_.configured) return fail("this character has no balance controller");
  ctl_.balanceEnabled = io[0] != 0;
  ctl_.balanceForward = io[1];
  ctl_.balanceLateral = io[2];
  return 0;
}

int Simulation::setGrips() {
  if (!finalized_) return fail("sim_finalize was not called");
  for (size_t i = 0; i < grips_.size(); ++i) {
    if (std::isnan(io[i])) continue;
    gripState_[i].held = io[i] != 0;
    if (!gripState_[i].held) engageGrip(static_cast<int>(i), false);
  }
  return 0;
}

// Joins a held grip's points once they are within reach: the ball joint's anchor is the midpoint
// of the two points, in each body's frame, so it engages without a jolt at the current separation.
void Simulation::updateGrips() {
  for (size_t i = 0; i < grips_.size(); ++i) {
    GripState& st = gripState_[i];
    if (!st.held || st.engaged) continue;
    const Grip& g = grips_[i];
    const Vec3 a = rotate(bodyQuat(g.bodyA), g.pointA) + bodyPos(g.bodyA);
    const Vec3 b = rotate(bodyQuat(g.bodyB), g.pointB) + bodyPos(g.bodyB);
    if (length(a - b) > g.reach) continue;
    const Vec3 mid = (a + b) * 0.5;
    const Vec3 la = rotateInverse(bodyQuat(g.bodyA), mid - bodyPos(g.bodyA));
    const Vec3 lb = rotateInverse(bodyQuat(g.bodyB), mid - bodyPos(g.bodyB));
    st.anchorA[0] = la.x; st.anchorA[1] = la.y; st.anchorA[2] = la.z;
    st.anchorB[0] = lb.x; st.anchorB[1] = lb.y; st.anchorB[2] = lb.z;
    engageGrip(static_cast<int>(i), true);
  }
}

void Simulation::engageGrip(int i, bool on) {
  GripState& st = gripState_[i];
  dxJointBall* joint = static_cast<dxJointBall*>(grips_[i].joint);
  if (on) {
    // ODE's own fields, written directly (as snapshots do with bodies): exact to the bit.
    for (int k = 0; k < 3; ++k) {
      joint->anchor1[k] = st.anchorA[k];
      joint->anchor2[k] = st.anchorB[k];
    }
    dJointEnable(grips_[i].joint);
  } else {
    dJointDisable(grips_[i].joint);
  }
  st.engaged = on ? 1 : 0;
}

double Simulation::balanceOffset() {
  if (!ctl_.balanceEnabled) return 0;
  const BalanceConfig& c = balance_;
  // Heading: the heading body's forward (+Z) axis, flattened onto the ground (or in its own plane).
  Vec3 fwd = rotate(bodyQuat(c.headingBody), {0, 0, 1});
  if (!c.inHeadingPlane) fwd.y = 0;
  const double len = length(fwd);
  if (len < 1e-6) return 0;
  fwd = fwd * (1.0 / len);
  Vec3 com, vel;
  centreOfMass(com, vel);
  const Vec3 support = (bodyPos(c.supportL) + bodyPos(c.supportR)) * 0.5;
  const double error = dot(com - support, fwd) - (drives_.empty() ? ctl_.balanceForward : ctl_.balanceForward + channelBalanceForward_);
  const double offset = c.kp * error + c.kd * dot(vel, fwd);
  return std::max(-c.maxOffset, std::min(c.maxOffset, offset));
}

}  // namespace airtime
