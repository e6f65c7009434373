// What the core's translation units share and nothing outside them sees: constants and small
// geometry helpers. One file per mechanism of the step (simulation.cpp: the lifecycle, stepping and
// snapshots; body.cpp: bodies, joints and servos; contact.cpp: terrain and contacts; media.cpp:
// water and air; control.cpp: balance, stabilizer, grips and channels; sensors.cpp: the touchdown
// sensor and the run's end), all methods of one Simulation.
#ifndef AIRTIME_INTERNAL_H
#define AIRTIME_INTERNAL_H

#include <cmath>

#include "simulation.h"

namespace airtime {
namespace internal {

// Collision categories: the character's segments collide with the statics (and, with
// self-collision, each other), never statics with statics.
constexpr unsigned kCharacterCategory = 1;
constexpr unsigned kStaticCategory = 2;
constexpr int kMaxContactsPerPair = 4;
constexpr int kWaterSamples = 4;
// Ball joints have no ODE stops; these penalty gains hold them inside their ranges.
constexpr double kLimitStiffness = 600;   // N*m/rad beyond the range
constexpr double kImpactTimeConstant = 0.02; // s: the landing impact is read as a force plate would

inline Vec3 toVec(const dReal* v) { return {v[0], v[1], v[2]}; }

inline int principalAxis(Vec3 a) {
  const double ax = std::fabs(a.x), ay = std::fabs(a.y), az = std::fabs(a.z);
  if (ax >= ay && ax >= az) return 0;
  return ay >= az ? 1 : 2;
}
inline double component(Vec3 v, int i) { return i == 0 ? v.x : (i == 1 ? v.y : v.z); }

// The value of an angle (known modulo 2 pi) nearest the middle of [lo, hi].
inline double nearestInRange(double angle, double lo, double hi) {
  const double twoPi = 6.28318530717958647692;
  return angle - twoPi * std::round((angle - 0.5 * (lo + hi)) / twoPi);
}
inline double rangeViolation(double angle, double lo, double hi) {
  return angle < lo ? lo - angle : (angle > hi ? angle - hi : 0);
}

// 3x3 rotation matrix (row-major) of q.
inline void quatToMatrix(Quat q, double m[3][3]) {
  const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  m[0][0] = 1 - 2 * (yy + zz); m[0][1] = 2 * (xy - wz);     m[0][2] = 2 * (xz + wy);
  m[1][0] = 2 * (xy + wz);     m[1][1] = 1 - 2 * (xx + zz); m[1][2] = 2 * (yz - wx);
  m[2][0] = 2 * (xz - wy);     m[2][1] = 2 * (yz + wx);     m[2][2] = 1 - 2 * (xx + yy);
}

}  // namespace internal
}  // namespace airtime

#endif
