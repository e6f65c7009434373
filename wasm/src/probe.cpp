// The probe: what the physics overlays draw (contact points and forces, the balance target),
// read after a step and never read by it. ODE's joint feedback only reports the force a solved
// constraint applied, so a probed run reaches the same states as an unprobed one, bit for bit.
#include "internal.h"

namespace airtime {

using namespace internal;

int Simulation::setProbe(int on) {
  if (!finalized_) return fail("the probe needs a finalized scene");
  probeOn_ = on != 0;
  probeContacts_ = 0;
  probe_[SIM_PROBE_CONTACTS] = 0;
  return 0;
}

// One contact of body `body` with the surroundings, as collide() creates it.
void Simulation::probeContact(int body, const dContactGeom& g, dJointID joint) {
  if (probeContacts_ >= SIM_PROBE_MAX_CONTACTS) return;
  const int k = probeContacts_++;
  dJointSetFeedback(joint, &probeFeedback_[k]);
  double* c = probe_ + SIM_PROBE_HEADER + k * SIM_PROBE_CONTACT_DOUBLES;
  c[0] = body;
  c[1] = g.pos[0];
  c[2] = g.pos[1];
  c[3] = g.pos[2];
}

// After the solve, before the contact group is emptied: each recorded contact's force on its body.
void Simulation::readProbeForces() {
  for (int k = 0; k < probeContacts_; ++k) {
    double* c = probe_ + SIM_PROBE_HEADER + k * SIM_PROBE_CONTACT_DOUBLES;
    c[4] = probeFeedback_[k].f1[0];
    c[5] = probeFeedback_[k].f1[1];
    c[6] = probeFeedback_[k].f1[2];
  }
  probe_[SIM_PROBE_CONTACTS] = probeContacts_;
}

void Simulation::writeProbe() {
  if (!finalized_) return;
  if (!probeOn_) probe_[SIM_PROBE_CONTACTS] = 0;
  Vec3 com, vel;
  centreOfMass(com, vel);
  double* p = probe_;
  p[SIM_PROBE_COM] = com.x;
  p[SIM_PROBE_COM + 1] = com.y;
  p[SIM_PROBE_COM + 2] = com.z;
  const BalanceConfig& c = balance_;
  const bool on = c.configured && ctl_.balanceEnabled;
  p[SIM_PROBE_BALANCE_ON] = on ? 1 : 0;
  Vec3 support = com, target = com;
  if (on) {
    // As balanceOffset() reads it: the heading body's forward axis, flattened unless in its plane.
    Vec3 fwd = rotate(bodyQuat(c.headingBody), {0, 0, 1});
    if (!c.inHeadingPlane) fwd.y = 0;
    const double len = length(fwd);
    support = (bodyPos(c.supportL) + bodyPos(c.supportR)) * 0.5;
    const double forward = drives_.empty() ? ctl_.balanceForward : ctl_.balanceForward + channelBalanceForward_;
    target = len < 1e-6 ? support : support + fwd * (forward / len);
  }
  p[SIM_PROBE_SUPPORT] = support.x;
  p[SIM_PROBE_SUPPORT + 1] = support.y;
  p[SIM_PROBE_SUPPORT + 2] = support.z;
  p[SIM_PROBE_TARGET] = target.x;
  p[SIM_PROBE_TARGET + 1] = target.y;
  p[SIM_PROBE_TARGET + 2] = target.z;
}

}  // namespace airtime
