// Media the body moves through: water (buoyancy, drag, the entry metrics) and air (drag).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "internal.h"
#include "simulation.h"

namespace airtime {
using namespace internal;

int Simulation::setAir() {
  if (!world_ || finalized_) return fail("air must be set between sim_begin and sim_finalize");
  if (!(io[0] > 0 && io[0] < 10)) return fail("air density must be in (0, 10) kg/m^3");
  air_.enabled = true;
  air_.density = io[0];
  air_.wind = {io[1], io[2], io[3]};
  return 0;
}

int Simulation::setWater() {
  if (!world_ || finalized_) return fail("water must be set between sim_begin and sim_finalize");
  const int nb = static_cast<int>(bodies_.size());
  WaterConfig w;
  w.enabled = true;
  w.surfaceY = io[0];
  w.density = io[1];
  w.dragScale = io[2];
  w.angularDamping = io[3];
  w.axisFromA = static_cast<int>(io[4]);
  w.axisFromB = static_cast<int>(io[5]);
  w.axisTo = static_cast<int>(io[6]);
  const int k = static_cast<int>(io[7]);
  if (k < 0 || k > nb) return fail("upper-body count out of range");
  for (int i = 0; i < k; ++i) {
    const int b = static_cast<int>(io[8 + i]);
    if (b < 0 || b >= nb) return fail("upper-body index out of range");
    w.upperBody.push_back(b);
  }
  for (int b : {w.axisFromA, w.axisFromB, w.axisTo})
    if (b < 0 || b >= nb) return fail("water body-axis index out of range");
  water_ = w;
  return 0;
}

void Simulation::applyWater() {
  const double g = -gravityY_;
  const double rho = water_.density;
  for (Body& b : bodies_) {
    const Quat q = bodyQuat(static_cast<int>(&b - bodies_.data()));
    const Vec3 com = toVec(dBodyGetPosition(b.id));
    const Vec3 axis = rotate(q, b.localAxis);
    // Quick reject: the whole body above the surface.
    if (com.y - b.halfSpan - b.radius > water_.surfaceY) continue;
    const Vec3 v0 = toVec(dBodyGetLinearVel(b.id));
    const Vec3 w = toVec(dBodyGetAngularVel(b.id));
    const double segment = 2 * b.halfSpan / kWaterSamples;
    const double areaNormal = 2 * b.radius * segment;
    const double areaAxial = 3.14159265358979323846 * b.radius * b.radius;
    double submergedTotal = 0;
    for (int s = 0; s < kWaterSamples; ++s) {
      const double along = -b.halfSpan + segment * (s + 0.5);
      const Vec3 p = com + axis * along;
      // Fraction under water of a slab 2r thick centred on the sample point (smooth, no jitter).
      const double f = std::max(0.0, std::min(1.0, (water_.surfaceY - p.y) / (2 * b.radius) + 0.5));
      if (f <= 0) continue;
      submergedTotal += f;
      const Vec3 v = v0 + cross(w, p - com);
      const Vec3 va = axis * dot(v, axis);
      const Vec3 vn = v - va;
      const double k = 0.5 * rho * water_.dragScale * f;
      // Axial drag acts on the end caps only: give it to the two end samples.
      const double axialShare = (s == 0 || s == kWaterSamples - 1) ? 0.5 : 0.0;
      const Vec3 drag = vn * (-k * b.def.cdNormal * areaNormal * length(vn)) +
                        va * (-k * b.def.cdAxial * areaAxial * axialShare * length(va));
      const double buoyancy = rho * g * (b.volume / kWaterSamples) * f;
      dBodyAddForceAtPos(b.id, drag.x, drag.y + buoyancy, drag.z, p.x, p.y, p.z);
    }
    if (submergedTotal > 0 && water_.angularDamping > 0) {
      // Rotational drag as a decay rate (1/s) on each body axis, scaled by that axis' inertia so
      // light segments are not over-damped (an explicit torque c*w would be unstable on them).
      const double c = -water_.angularDamping * submergedTotal / kWaterSamples;
      const Vec3 wb = rotateInverse(q, w);
      const Vec3 tb{c * b.def.inertia.x * wb.x, c * b.def.inertia.y * wb.y, c * b.def.inertia.z * wb.z};
      const Vec3 tw = rotate(q, tb);
      dBodyAddTorque(b.id, tw.x, tw.y, tw.z);
    }
  }
}

void Simulation::applyAir() {
  const double half = 0.5 * air_.density;
  for (Body& b : bodies_) {
    const Vec3 v = toVec(dBodyGetLinearVel(b.id)) - air_.wind;
    const Vec3 axis = rotate(bodyQuat(static_cast<int>(&b - bodies_.data())), b.localAxis);
    const Vec3 va = axis * dot(v, axis);
    const Vec3 vn = v - va;
    const double areaNormal = 2 * b.radius * 2 * b.halfSpan;
    const double areaAxial = 3.14159265358979323846 * b.radius * b.radius;
    const Vec3 drag = vn * (-half * b.def.cdNormal * areaNormal * length(vn)) + va * (-half * b.def.cdAxial * areaAxial * length(va));
    dBodyAddForce(b.id, drag.x, drag.y, drag.z);
  }
}

// The lowest (side -1) or highest (side +1) world y of a body's collision shape.
double Simulation::verticalExtent(const Body& b, int side) const {
  const int i = static_cast<int>(&b - bodies_.data());
  const Quat q = bodyQuat(i);
  const double y = dBodyGetPosition(b.id)[1];
  double half = 0;
  switch (b.def.shape) {
    case SIM_SHAPE_SPHERE:
      half = b.def.dims[0];
      break;
    case SIM_SHAPE_CAPSULE:
      half = std::fabs(rotate(q, {0, 1, 0}).y) * 0.5 * b.def.dims[1] + b.def.dims[0];
      break;
    default:  // box
      half = 0.5 * (std::fabs(rotate(q, {1, 0, 0}).y) * b.def.dims[0] + std::fabs(rotate(q, {0, 1, 0}).y) * b.def.dims[1] +
                    std::fabs(rotate(q, {0, 0, 1}).y) * b.def.dims[2]);
  }
  return y + side * half;
}

void Simulation::updateMetrics(double dt) {
  double* m = ctl_.metrics;
  double energy = 0;
  for (const Body& b : bodies_) {
    const Vec3 v = toVec(dBodyGetLinearVel(b.id));
    energy += 0.5 * b.def.mass * dot(v, v);
  }
  m[SIM_METRIC_MAX_ENERGY] = std::max(m[SIM_METRIC_MAX_ENERGY], energy);
  if (!water_.enabled || ctl_.upperSubmerged) return;

  auto lowest = [&](const Body& b) { return verticalExtent(b, -1); };
  auto highest = [&](const Body& b) { return verticalExtent(b, 1); };
  if (!ctl_.touchedWater) {
    for (const Body& b : bodies_)
      if (lowest(b) < water_.surfaceY) {
        ctl_.touchedWater = 1;
        break;
      }
  }
  if (!ctl_.touchedWater) return;
  const Vec3 from = (bodyPos(water_.axisFromA) + bodyPos(water_.axisFromB)) * 0.5;
  Vec3 axis = bodyPos(water_.axisTo) - from;
  const double len = length(axis);
  const double angle = len > 0 ? std::acos(std::max(-1.0, std::min(1.0, -axis.y / len))) : 0;
  if (m[SIM_METRIC_FIRST_WATER_TOUCH] < 0) {
    m[SIM_METRIC_FIRST_WATER_TOUCH] = ctl_.time;
    m[SIM_METRIC_ENTRY_ANGLE_TOUCH] = angle;
  }
  m[SIM_METRIC_ENTRY_COST] += angle * dt;
  bool submerged = true;
  for (int i : water_.upperBody)
    if (highest(bodies_[i]) > water_.surfaceY) {
      submerged = false;
      break;
    }
  if (submerged) {
    ctl_.upperSubmerged = 1;
    m[SIM_METRIC_UPPER_SUBMERGED] = ctl_.time;
    const double window = ctl_.time - m[SIM_METRIC_FIRST_WATER_TOUCH];
    m[SIM_METRIC_ENTRY_ANGLE_MEAN] = window > 0 ? m[SIM_METRIC_ENTRY_COST] / window : angle;
  }
}

}  // namespace airtime
