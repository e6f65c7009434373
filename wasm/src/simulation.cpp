#include "simulation.h"

// The simulation's lifecycle (build, finalize, reset), the step, frames and states, and snapshots.
#include "internal.h"

#include <algorithm>
#include <chrono>
#ifdef __EMSCRIPTEN__
#include <emscripten.h>
#endif
#include <cmath>
#include <cstdio>
#include <utility>
#include <cstdarg>
#include <cstdlib>
#include <cstring>

// ODE's internal body layout: snapshots write q and R directly, because dBodySetQuaternion
// renormalises and would change the last bits of a restored state.
#include "objects.h"
#include "joints/ball.h"

#include "airtime_sim.h"

namespace airtime {
using namespace internal;
namespace {

// The profile's clock (microseconds).
double nowMicroseconds() {
#ifdef __EMSCRIPTEN__
  return emscripten_get_now() * 1000.0;
#else
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
#endif
}

constexpr double kMaxSpin = 1000;          // rad/s: no body part spins that fast
constexpr uint32_t kSnapshotMagic = 0x41495254;  // "AIRT"

// Bounded: a layout that outgrows the buffer sized at finalize stops writing (and the caller,
// seeing `at` past the end, reports it) instead of corrupting the heap.
template <typename T>
void put(std::vector<unsigned char>& buf, size_t& at, const T& value) {
  if (at + sizeof(T) <= buf.size()) std::memcpy(buf.data() + at, &value, sizeof(T));
  at += sizeof(T);
}
template <typename T>
void take(const std::vector<unsigned char>& buf, size_t& at, T& value) {
  if (at + sizeof(T) <= buf.size()) std::memcpy(&value, buf.data() + at, sizeof(T));
  at += sizeof(T);
}

// ODE reports through these; its defaults print and abort(), which reaches JS as an opaque trap.
// Here messages go to stderr (printErr: the console in a browser, stderr in Node); errors and
// failed debug checks do too and then abort (ODE cannot go on), which the worker's onAbort reports.
char gOdeMessage[512];
void printOdeMessage(int num, const char* msg, va_list ap) {
  int n = std::snprintf(gOdeMessage, sizeof(gOdeMessage), "ODE %d: ", num);
  std::vsnprintf(gOdeMessage + n, sizeof(gOdeMessage) - n, msg, ap);
  std::fprintf(stderr, "%s\n", gOdeMessage);
}
void odeFatal(int num, const char* msg, va_list ap) {
  printOdeMessage(num, msg, ap);
  std::abort();
}

}  // namespace

Simulation::Simulation() {
  dInitODE2(0);
  // The trimesh colliders keep per-thread caches: without them a mesh contact reads through null.
  dAllocateODEDataForThread(dAllocateMaskAll);
  dSetErrorHandler(odeFatal);
  dSetDebugHandler(odeFatal);
  dSetMessageHandler(printOdeMessage);
}

Simulation::~Simulation() {
  destroyWorld();
  dCloseODE();
}

void Simulation::destroyWorld() {
  if (contacts_) dJointGroupDestroy(contacts_);
  if (space_) dSpaceDestroy(space_);  // destroys the geoms it holds
  for (Static& st : statics_) {
    if (st.heights) dGeomHeightfieldDataDestroy(st.heights);
    if (st.mesh) dGeomTriMeshDataDestroy(st.mesh);
  }
  if (world_) dWorldDestroy(world_);  // destroys bodies and joints
  contacts_ = nullptr;
  space_ = nullptr;
  world_ = nullptr;
  bodies_.clear();
  joints_.clear();
  dofs_.clear();
  statics_.clear();
  materials_.clear();
  anyEdge_ = false;
  edgeState_ = EdgeState{};
  fixedJoints_.clear();
  fixedPairs_.clear();
  build_.clear();
  water_ = WaterConfig{};
  air_ = AirConfig{};
  stabilizer_ = StabilizerConfig{};
  std::fill(std::begin(stabilizerOut_), std::end(stabilizerOut_), 0.0);
  runEndRule_ = SIM_RUN_END_NONE;
  runEndDelaySteps_ = 0;
  balance_ = BalanceConfig{};
  self_ = SelfCollisionConfig{};
  touchdown_ = TouchdownConfig{};
  touchdownState_ = TouchdownState{};
  jointed_.clear();
  grips_.clear();
  gripState_.clear();
  drives_.clear();
  std::fill(std::begin(channels_), std::end(channels_), 0.0);
  channelDofOffset_.clear();
  channelBalanceForward_ = 0;
  ctl_ = ControllerState{};
  finalized_ = false;
}

int Simulation::fail(const std::string& message) {
  lastError = message;
  return -1;
}

int Simulation::begin() {
  destroyWorld();
  lastError.clear();
  dt_ = io[0];
  gravityY_ = io[1];
  contactErp_ = io[2];
  contactCfm_ = io[3];
  maxSpeed_ = io[4];
  solverIterations_ = static_cast<int>(io[5]);
  jointErp_ = io[6];
  if (!(dt_ > 0 && dt_ <= 0.01)) return fail("time step must be in (0, 0.01] s");
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0, gravityY_, 0);
  dWorldSetERP(world_, jointErp_);
  dWorldSetCFM(world_, 1e-9);
  if (solverIterations_ > 0) dWorldSetQuickStepNumIterations(world_, solverIterations_);
  space_ = dSimpleSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  materials_.assign(SIM_MAX_MATERIALS * SIM_MAX_SURFACES, ContactMaterial{});
  build_.assign(SIM_BUILD_DOUBLES, 0.0);
  dRandSetSeed(0);
  probeOn_ = false;
  probeContacts_ = 0;
  probe_[SIM_PROBE_CONTACTS] = 0;
  return 0;
}

int Simulation::finalize() {
  if (!world_) return fail("sim_begin was not called");
  if (bodies_.empty()) return fail("the scene has no bodies");
  double total = 0;
  Vec3 com;
  for (const Body& b : bodies_) {
    total += b.def.mass;
    com = com + b.def.zeroPos * b.def.mass;
  }
  zeroCom_ = com * (1.0 / total);
  jointed_.assign(bodies_.size(), 0);
  for (const Joint& j : joints_) {
    jointed_[j.parent] |= 1u << j.child;
    jointed_[j.child] |= 1u << j.parent;
  }
  for (const auto& [parent, child] : fixedPairs_) {
    jointed_[parent] |= 1u << child;
    jointed_[child] |= 1u << parent;
  }
  for (Body& b : bodies_)
    dGeomSetCollideBits(b.geom, b.def.collides ? kStaticCategory | (self_.enabled ? kCharacterCategory : 0) : 0);
  gripState_.assign(grips_.size(), GripState{});
  // Every pair that could touch: body-body and body-static.
  pairs_.assign(bodies_.size() * (bodies_.size() - 1) / 2 + bodies_.size() * statics_.size() + 1, Pair{});
  frame_.assign(bodies_.size() * SIM_FRAME_FLOATS_PER_BODY, 0.f);
  state_.assign(bodies_.size() * SIM_STATE_DOUBLES_PER_BODY, 0.0);
  touch_.assign(bodies_.size(), 0);
  dofAngles_.assign(dofs_.size(), 0.0);
  dofTargets_.assign(dofs_.size(), 0.0);
  channelDofOffset_.assign(dofs_.size(), 0.0);
  // Snapshot layout: header, per body (pos 3, q 4, R 12, lvel 3, avel 3), per dof (5), controller.
  const size_t size = 4 * sizeof(uint32_t) + bodies_.size() * 25 * sizeof(double) +
                      dofs_.size() * 5 * sizeof(double) + grips_.size() * sizeof(GripState) +
                      sizeof(ControllerState) + (touchdown_.enabled ? sizeof(TouchdownState) : 0) +
                      (drives_.empty() ? 0 : sizeof(channels_)) + (anyEdge_ ? sizeof(EdgeState) : 0);
  snapshot_.assign(size, 0);
  finalized_ = true;
  io[0] = 0; io[1] = 0; io[2] = 0; io[3] = 0;
  return reset();
}

int Simulation::reset() {
  if (!finalized_) return fail("sim_finalize was not called");
  const Vec3 place{io[0], io[1], io[2]};
  // With no pitch the turn is the yaw alone, bit for bit (no product with an identity quaternion).
  const Quat turn = io[4] == 0 ? axisAngle({0, 1, 0}, io[3]) : axisAngle({0, 1, 0}, io[3]) * axisAngle({1, 0, 0}, io[4]);
  for (Body& b : bodies_) {
    const Vec3 p = rotate(turn, b.def.zeroPos) + place;
    dBodySetPosition(b.id, p.x, p.y, p.z);
    const Quat o = b.def.rotated ? turn * b.def.zeroRot : turn;
    const dQuaternion q = {o.w, o.x, o.y, o.z};
    dBodySetQuaternion(b.id, q);
    dBodySetLinearVel(b.id, 0, 0, 0);
    dBodySetAngularVel(b.id, 0, 0, 0);
    dBodySetForce(b.id, 0, 0, 0);
    dBodySetTorque(b.id, 0, 0, 0);
    b.touching = false;
  }
  for (Dof& d : dofs_) {
    d.from = d.to = 0;
    d.elapsed = d.duration = 0;
    d.gainScale = 1;
  }
  for (size_t i = 0; i < grips_.size(); ++i) {
    engageGrip(static_cast<int>(i), false);
    gripState_[i] = GripState{};
  }
  ctl_ = ControllerState{};
  ctl_.stabilizerOn = stabilizer_.configured && stabilizer_.onAtReset ? 1 : 0;
  touchdownState_ = TouchdownState{};
  edgeState_ = EdgeState{};
  std::fill(std::begin(channels_), std::end(channels_), 0.0);
  applyChannels();
  blowUp_[0] = blowUp_[1] = blowUp_[2] = 0;
  dRandSetSeed(0);
  return 0;
}

Quat Simulation::bodyQuat(int i) const {
  const dReal* q = dBodyGetQuaternion(bodies_[i].id);
  return {q[0], q[1], q[2], q[3]};
}
Vec3 Simulation::bodyPos(int i) const { return toVec(dBodyGetPosition(bodies_[i].id)); }
Vec3 Simulation::bodyAngVel(int i) const { return toVec(dBodyGetAngularVel(bodies_[i].id)); }

// What stops a run: a state that is no longer finite, or a body moving or spinning faster than
// anything a human body does (the scene's speed limit; 1000 rad/s). Records why in blowUp_.
bool Simulation::checkBlownUp() {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const dBodyID id = bodies_[i].id;
    const dReal* p = dBodyGetPosition(id);
    const dReal* v = dBodyGetLinearVel(id);
    const dReal* w = dBodyGetAngularVel(id);
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(p[k]) || !std::isfinite(v[k]) || !std::isfinite(w[k])) return blowUp(SIM_BLOWUP_NOT_FINITE, i, 0);
    const double speed = length(toVec(v)), spin = length(toVec(w));
    if (speed > maxSpeed_) return blowUp(SIM_BLOWUP_SPEED, i, speed);
    if (spin > kMaxSpin) return blowUp(SIM_BLOWUP_SPIN, i, spin);
  }
  return false;
}

bool Simulation::blowUp(int reason, size_t body, double value) {
  blowUp_[0] = reason;
  blowUp_[1] = static_cast<double>(body);
  blowUp_[2] = value;
  return true;
}

int Simulation::step(int count) {
  if (!finalized_) return SIM_STATUS_NOT_READY;
  // The profile's clock, read only while profiling (a branch per part otherwise).
  const bool timed = profileOn_;
  double mark = timed ? nowMicroseconds() : 0;
  double parts[SIM_PROFILE_PARTS] = {};
  const auto lap = [&](int part) {
    if (!timed) return;
    const double t = nowMicroseconds();
    parts[part] += t - mark;
    mark = t;
  };
  for (int s = 0; s < count && ctl_.status == SIM_STATUS_OK && !runEnded(); ++s) {
    for (Body& b : bodies_) b.touching = false;
    applyJointServos();
    lap(SIM_PROFILE_SERVOS);
    if (water_.enabled) applyWater();
    if (air_.enabled) applyAir();
    lap(SIM_PROFILE_MEDIA);
    // A dug-in edge (last step's, for the torque applied before collision) switches the stabilizer
    // off while it lasts, so the fall it throws is not propped up.
    const bool dug = anyEdge_ && edgeState_.out[SIM_EDGE_DUG] != 0;
    if (ctl_.stabilizerOn && stabilizer_.kind == SIM_STABILIZER_UPRIGHT && !dug) applyUprightTorque();
    updateGrips();
    lap(SIM_PROFILE_CONTROLLERS);
    collide();
    lap(SIM_PROFILE_COLLISION);
    if (stabilizer_.apparent) trackComAcceleration();
    if (ctl_.stabilizerOn && stabilizer_.kind == SIM_STABILIZER_LEAN) applyLeanForce();
    else if (!ctl_.stabilizerOn) {
      std::fill(std::begin(stabilizerOut_), std::end(stabilizerOut_), 0.0);
      std::fill(std::begin(ctl_.stabilizerForce), std::end(ctl_.stabilizerForce), 0.0);
    }
    lap(SIM_PROFILE_CONTROLLERS);
    if (timed && profileSplit_ && solverIterations_ > 0) {
      solveOnceForProfile();
      lap(SIM_PROFILE_ROWS);
    }
    if (solverIterations_ > 0) dWorldQuickStep(world_, dt_);
    else dWorldStep(world_, dt_);
    if (timed) {
      const double t = nowMicroseconds(), solve = t - mark;
      // With the split, the one-iteration solve stands for building the rows; the rest is iterating.
      parts[SIM_PROFILE_ITERATIONS] += profileSplit_ ? std::max(0.0, solve - parts[SIM_PROFILE_ROWS]) : solve;
      mark = t;
    }
    if (probeOn_) readProbeForces();  // the feedback lives with the contact joints
    // The step's phase, for the profile: touching, in the air, or in the water once it is entered.
    int touching = 0;
    if (timed)
      for (const Body& b : bodies_) touching |= b.touching ? 1 : 0;
    dJointGroupEmpty(contacts_);
    for (Dof& d : dofs_)
      if (d.elapsed < d.duration) d.elapsed = std::min(d.duration, d.elapsed + dt_);
    ctl_.steps += 1;
    ctl_.time = ctl_.steps * dt_;  // from the count, so time never accumulates rounding
    if (checkBlownUp()) {
      ctl_.status = SIM_STATUS_BLOWN_UP;
      static const char* const kWhy[] = {"", "a state that is not finite", "a runaway speed", "a runaway spin"};
      lastError = "the simulation blew up at t = " + std::to_string(ctl_.time) + " s (" +
                  kWhy[static_cast<int>(blowUp_[0])] + " of body " + std::to_string(static_cast<int>(blowUp_[1])) +
                  "); stepping stopped";
      break;
    }
    updateMetrics(dt_);
    if (touchdown_.enabled) updateTouchdown();
    if (anyEdge_) {
      if (!edgeSeen_) edgeState_.out[SIM_EDGE_ANGLE] = edgeState_.out[SIM_EDGE_SLIP] = 0;  // in the air
      edgeState_.out[SIM_EDGE_DUG] = edgeCaught_ ? 1 : 0;
      if (edgeCaught_ && edgeState_.out[SIM_EDGE_CATCH_TIME] < 0) edgeState_.out[SIM_EDGE_CATCH_TIME] = ctl_.time;
    }
    if (timed) {
      lap(SIM_PROFILE_AFTER);
      const int phase = touching ? 0 : ctl_.touchedWater ? 2 : 1;
      double* out = profile_ + phase * SIM_PROFILE_PARTS;
      out[SIM_PROFILE_STEPS] += 1;
      for (int k = 1; k < SIM_PROFILE_PARTS; ++k) {
        out[k] += parts[k];
        parts[k] = 0;
      }
      mark = nowMicroseconds();  // the bookkeeping above is not the next step's
    }
  }
  return status();
}

int Simulation::setProfile(int on, int split) {
  profileOn_ = on != 0;
  profileSplit_ = split != 0;
  std::fill(std::begin(profile_), std::end(profile_), 0.0);
  return 0;
}

// The profile's split: the solve run once with a single iteration on this step's inputs, then every
// body put back as it was (position, both orientations, velocities and the forces accumulated for
// this step, which a step clears), so the real solve that follows starts from the same bits.
void Simulation::solveOnceForProfile() {
  struct Saved {
    dReal pos[4], R[12], q[4], lvel[4], avel[4], facc[4], tacc[4];
  };
  Saved saved[SIM_MAX_BODIES];
  const size_t n = std::min(bodies_.size(), static_cast<size_t>(SIM_MAX_BODIES));
  for (size_t i = 0; i < n; ++i) {
    const dxBody* b = bodies_[i].id;
    std::memcpy(saved[i].pos, b->posr.pos, sizeof saved[i].pos);
    std::memcpy(saved[i].R, b->posr.R, sizeof saved[i].R);
    std::memcpy(saved[i].q, b->q, sizeof saved[i].q);
    std::memcpy(saved[i].lvel, b->lvel, sizeof saved[i].lvel);
    std::memcpy(saved[i].avel, b->avel, sizeof saved[i].avel);
    std::memcpy(saved[i].facc, b->facc, sizeof saved[i].facc);
    std::memcpy(saved[i].tacc, b->tacc, sizeof saved[i].tacc);
  }
  dWorldSetQuickStepNumIterations(world_, 1);
  dWorldQuickStep(world_, dt_);
  dWorldSetQuickStepNumIterations(world_, solverIterations_);
  for (size_t i = 0; i < n; ++i) {
    dxBody* b = bodies_[i].id;
    std::memcpy(b->posr.pos, saved[i].pos, sizeof saved[i].pos);
    std::memcpy(b->posr.R, saved[i].R, sizeof saved[i].R);
    std::memcpy(b->q, saved[i].q, sizeof saved[i].q);
    std::memcpy(b->lvel, saved[i].lvel, sizeof saved[i].lvel);
    std::memcpy(b->avel, saved[i].avel, sizeof saved[i].avel);
    std::memcpy(b->facc, saved[i].facc, sizeof saved[i].facc);
    std::memcpy(b->tacc, saved[i].tacc, sizeof saved[i].tacc);
    // Geoms follow their bodies' moves lazily: mark them moved again, as the real step would.
    dBodySetPosition(b, b->posr.pos[0], b->posr.pos[1], b->posr.pos[2]);
  }
}

void Simulation::writeFrame() {
  float* f = frame_.data();
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const dReal* p = dBodyGetPosition(bodies_[i].id);
    const dReal* q = dBodyGetQuaternion(bodies_[i].id);
    float* o = f + i * SIM_FRAME_FLOATS_PER_BODY;
    o[0] = static_cast<float>(p[0]);
    o[1] = static_cast<float>(p[1]);
    o[2] = static_cast<float>(p[2]);
    o[3] = static_cast<float>(q[1]);
    o[4] = static_cast<float>(q[2]);
    o[5] = static_cast<float>(q[3]);
    o[6] = static_cast<float>(q[0]);
  }
}

void Simulation::writeState() {
  double* s = state_.data();
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const dBodyID id = bodies_[i].id;
    const dReal* p = dBodyGetPosition(id);
    const dReal* q = dBodyGetQuaternion(id);
    const dReal* v = dBodyGetLinearVel(id);
    const dReal* w = dBodyGetAngularVel(id);
    double* o = s + i * SIM_STATE_DOUBLES_PER_BODY;
    o[0] = p[0]; o[1] = p[1]; o[2] = p[2];
    o[3] = q[1]; o[4] = q[2]; o[5] = q[3]; o[6] = q[0];
    o[7] = v[0]; o[8] = v[1]; o[9] = v[2];
    o[10] = w[0]; o[11] = w[1]; o[12] = w[2];
    touch_[i] = bodies_[i].touching ? 1 : 0;
  }
}

void Simulation::writeDofAngles() {
  for (const Joint& j : joints_) jointAngles(j, dofAngles_.data() + j.firstDof);
  for (size_t i = 0; i < dofs_.size(); ++i)
    dofTargets_[i] = drives_.empty() ? dofs_[i].current() : dofs_[i].current() + channelDofOffset_[i];
}

// One description of the snapshot layout, used in both directions: header (magic, body and dof
// counts, ODE's random seed), per body position, q, R, linear and angular velocity (ODE's own
// fields, so a restore is exact to the bit), per dof the interpolation state, then the controller.
// Touch flags are recomputed by the next step's collision pass, so they are not state.
template <bool kLoad>
void Simulation::transferState(size_t& at) {
  auto field = [&](auto& value) {
    if constexpr (kLoad) take(snapshot_, at, value);
    else put(snapshot_, at, value);
  };
  for (Body& b : bodies_) {
    dxBody* body = b.id;
    for (int i = 0; i < 3; ++i) field(body->posr.pos[i]);
    for (int i = 0; i < 4; ++i) field(body->q[i]);
    for (int i = 0; i < 12; ++i) field(body->posr.R[i]);
    for (int i = 0; i < 3; ++i) field(body->lvel[i]);
    for (int i = 0; i < 3; ++i) field(body->avel[i]);
  }
  for (Dof& d : dofs_) {
    field(d.from);
    field(d.to);
    field(d.elapsed);
    field(d.duration);
    field(d.gainScale);
  }
  for (GripState& g : gripState_) field(g);
  field(ctl_);
  if (touchdown_.enabled) field(touchdownState_);
  if (!drives_.empty()) field(channels_);
  if (anyEdge_) field(edgeState_);
}

int Simulation::saveSnapshot() {
  if (!finalized_) return fail("sim_finalize was not called");
  size_t at = 0;
  put(snapshot_, at, kSnapshotMagic);
  put(snapshot_, at, static_cast<uint32_t>(bodies_.size()));
  put(snapshot_, at, static_cast<uint32_t>(dofs_.size()));
  put(snapshot_, at, static_cast<uint32_t>(dRandGetSeed()));
  transferState<false>(at);
  if (at != snapshot_.size()) return fail("the snapshot layout does not match its size (a core bug)");
  return 0;
}

int Simulation::loadSnapshot() {
  if (!finalized_) return fail("sim_finalize was not called");
  size_t at = 0;
  uint32_t magic, nb, nd, seed;
  take(snapshot_, at, magic);
  take(snapshot_, at, nb);
  take(snapshot_, at, nd);
  take(snapshot_, at, seed);
  if (magic != kSnapshotMagic || nb != bodies_.size() || nd != dofs_.size())
    return fail("the snapshot does not belong to this scene");
  transferState<true>(at);
  if (at != snapshot_.size()) return fail("the snapshot layout does not match its size (a core bug)");
  applyChannels();
  for (size_t i = 0; i < grips_.size(); ++i) engageGrip(static_cast<int>(i), gripState_[i].engaged != 0);
  for (Body& b : bodies_) {
    for (dGeomID g = dBodyGetFirstGeom(b.id); g; g = dBodyGetNextGeom(g)) dGeomMoved(g);
    dBodySetForce(b.id, 0, 0, 0);
    dBodySetTorque(b.id, 0, 0, 0);
    b.touching = false;
  }
  dRandSetSeed(seed);
  return 0;
}

const char* Simulation::stateHash() {
  saveSnapshot();
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : snapshot_) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::snprintf(hash_, sizeof(hash_), "%016llx", static_cast<unsigned long long>(h));
  return hash_;
}

static_assert(sizeof(ControllerState) == 20 * sizeof(double) + 6 * sizeof(int32_t), "no padding");
static_assert(sizeof(GripState) == 6 * sizeof(double) + 2 * sizeof(int32_t), "no padding");
static_assert(SIM_MAX_BODIES <= 32, "body masks are 32 bits");

}  // namespace airtime
