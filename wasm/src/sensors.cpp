// Sensors computed inside the step: the touchdown sensor (landing, its impact), and the run's end.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "internal.h"
#include "simulation.h"

namespace airtime {
using namespace internal;

int Simulation::setRunEnd() {
  if (!world_ || finalized_) return fail("the run end must be set between sim_begin and sim_finalize");
  const int rule = static_cast<int>(io[0]);
  if (rule < SIM_RUN_END_NONE || rule > SIM_RUN_END_LANDED) return fail("unknown run-end rule");
  if (rule == SIM_RUN_END_SUBMERGED && !water_.enabled) return fail("run end 'submerged' needs water (set it first)");
  if (rule == SIM_RUN_END_LANDED && !touchdown_.enabled) return fail("run end 'landed' needs the touchdown sensor (set it first)");
  if (!(io[1] >= 0 && io[1] <= 60)) return fail("run-end delay must be in [0, 60] s");
  runEndRule_ = rule;
  runEndDelaySteps_ = static_cast<int>(std::lround(io[1] / dt_));
  return 0;
}

bool Simulation::runEnded() const {
  if (runEndRule_ == SIM_RUN_END_SUBMERGED) {
    const double at = ctl_.metrics[SIM_METRIC_UPPER_SUBMERGED];
    return at >= 0 && ctl_.steps >= std::lround(at / dt_) + runEndDelaySteps_;
  }
  if (runEndRule_ == SIM_RUN_END_LANDED) {
    const double* out = touchdownState_.out;
    if (out[SIM_SENSOR_WINDOW_CLOSED] != 1) return false;
    return ctl_.steps >= std::lround((out[SIM_SENSOR_TOUCHDOWN_TIME] + touchdown_.window) / dt_) + runEndDelaySteps_;
  }
  return false;
}

int Simulation::setTouchdownSensor() {
  if (!world_ || finalized_) return fail("sensors must be set between sim_begin and sim_finalize");
  const int nb = static_cast<int>(bodies_.size());
  TouchdownConfig c;
  c.axisFromA = static_cast<int>(io[0]);
  c.axisFromB = static_cast<int>(io[1]);
  c.axisTo = static_cast<int>(io[2]);
  c.minAir = io[3];
  c.window = io[4];
  const int k = static_cast<int>(io[5]);
  for (int b : {c.axisFromA, c.axisFromB, c.axisTo})
    if (b < 0 || b >= nb) return fail("touchdown sensor: axis body out of range");
  if (!(c.minAir >= 0 && c.window >= 0)) return fail("touchdown sensor: times must not be negative");
  if (k < 1 || k > nb) return fail("touchdown sensor: needs 1 to body-count landing bodies");
  for (int i = 0; i < k; ++i) {
    const int b = static_cast<int>(io[6 + i]);
    if (b < 0 || b >= nb) return fail("touchdown sensor: landing body out of range");
    c.landing |= 1u << b;
  }
  c.enabled = true;
  touchdown_ = c;
  return 0;
}

void Simulation::updateTouchdown() {
  TouchdownState& s = touchdownState_;
  double* out = s.out;
  // The surroundings' force on the character over the step just taken: its momentum's change
  // less gravity's share (the first step has no previous momentum: no reading).
  double mass = 0, p[3] = {0, 0, 0};
  for (const Body& b : bodies_) {
    const dReal* v = dBodyGetLinearVel(b.id);
    for (int k = 0; k < 3; ++k) p[k] += b.def.mass * v[k];
    mass += b.def.mass;
  }
  // A rigid ski stops in a step or two, a spike no body feels: the force is low-passed (20 ms).
  const double f[3] = {(p[0] - s.momentum[0]) / dt_, (p[1] - s.momentum[1]) / dt_ - mass * gravityY_, (p[2] - s.momentum[2]) / dt_};
  const double blend = ctl_.steps > 1 ? dt_ / (kImpactTimeConstant + dt_) : 0;
  for (int k = 0; k < 3; ++k) {
    s.force[k] += (f[k] - s.force[k]) * blend;
    s.momentum[k] = p[k];
  }
  const double bodyWeights = std::sqrt(s.force[0] * s.force[0] + s.force[1] * s.force[1] + s.force[2] * s.force[2]) /
                             (mass * std::fabs(gravityY_));
  bool any = false, landing = false, other = false;
  for (size_t i = 0; i < bodies_.size(); ++i) {
    if (!bodies_[i].touching) continue;
    any = true;
    if (touchdown_.landing >> i & 1u) landing = true;
    else other = true;
  }
  if (out[SIM_SENSOR_TOUCHDOWN_TIME] < 0) {
    if (!any) {
      if (s.airSince < 0) s.airSince = ctl_.time - dt_;  // the step that just ended touched nothing
    } else {
      if (landing && s.airSince >= 0 && ctl_.time - s.airSince >= touchdown_.minAir) {
        out[SIM_SENSOR_TOUCHDOWN_TIME] = ctl_.time;
        out[SIM_SENSOR_AIRTIME] = ctl_.time - s.airSince;
        const Vec3 axis = bodyPos(touchdown_.axisTo) - (bodyPos(touchdown_.axisFromA) + bodyPos(touchdown_.axisFromB)) * 0.5;
        const Vec3 n{s.normal[0], s.normal[1], s.normal[2]};
        const double len = length(axis) * length(n);
        out[SIM_SENSOR_AXIS_ERROR] = len > 0 ? std::acos(std::max(-1.0, std::min(1.0, dot(axis, n) / len))) : 0;
        if (other) out[SIM_SENSOR_OTHER_CONTACT] = 1;
        out[SIM_SENSOR_IMPACT] = bodyWeights;
      }
      s.airSince = -1;
    }
  } else if (out[SIM_SENSOR_WINDOW_CLOSED] == 0) {
    if (other) out[SIM_SENSOR_OTHER_CONTACT] = 1;
    out[SIM_SENSOR_IMPACT] = std::max(out[SIM_SENSOR_IMPACT], bodyWeights);
    if (ctl_.time >= out[SIM_SENSOR_TOUCHDOWN_TIME] + touchdown_.window - 1e-9) out[SIM_SENSOR_WINDOW_CLOSED] = 1;
  }
  s.normal[0] = s.normal[1] = s.normal[2] = 0;
}

}  // namespace airtime
