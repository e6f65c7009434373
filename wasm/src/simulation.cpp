#include "simulation.h"

#include <algorithm>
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
namespace {

constexpr unsigned kCharacterCategory = 1;
constexpr unsigned kStaticCategory = 2;
constexpr int kMaxContactsPerPair = 4;
constexpr int kWaterSamples = 4;
// Ball joints have no ODE stops; these penalty gains hold them inside their ranges.
constexpr double kLimitStiffness = 600;   // N*m/rad beyond the range
constexpr double kMaxSpin = 1000;          // rad/s: no body part spins that fast
constexpr double kImpactTimeConstant = 0.02; // s: the landing impact is read as a force plate would
constexpr uint32_t kSnapshotMagic = 0x41495254;  // "AIRT"

Vec3 toVec(const dReal* v) { return {v[0], v[1], v[2]}; }

int principalAxis(Vec3 a) {
  const double ax = std::fabs(a.x), ay = std::fabs(a.y), az = std::fabs(a.z);
  if (ax >= ay && ax >= az) return 0;
  return ay >= az ? 1 : 2;
}
double component(Vec3 v, int i) { return i == 0 ? v.x : (i == 1 ? v.y : v.z); }

// The value of an angle (known modulo 2 pi) nearest the middle of [lo, hi].
double nearestInRange(double angle, double lo, double hi) {
  const double twoPi = 6.28318530717958647692;
  return angle - twoPi * std::round((angle - 0.5 * (lo + hi)) / twoPi);
}
double rangeViolation(double angle, double lo, double hi) {
  return angle < lo ? lo - angle : (angle > hi ? angle - hi : 0);
}

// 3x3 rotation matrix (row-major) of q.
void quatToMatrix(Quat q, double m[3][3]) {
  const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  m[0][0] = 1 - 2 * (yy + zz); m[0][1] = 2 * (xy - wz);     m[0][2] = 2 * (xz + wy);
  m[1][0] = 2 * (xy + wz);     m[1][1] = 1 - 2 * (xx + zz); m[1][2] = 2 * (yz - wx);
  m[2][0] = 2 * (xz - wy);     m[2][1] = 2 * (yz + wx);     m[2][2] = 1 - 2 * (xx + yy);
}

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
  return 0;
}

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

int Simulation::addStatic() {
  if (!world_ || finalized_) return fail("statics must be added between sim_begin and sim_finalize");
  if (statics_.size() >= SIM_MAX_STATICS) return fail("too many statics");
  Static s;
  const int kind = static_cast<int>(io[0]);
  if (kind == SIM_SHAPE_BOX) {
    if (!(io[1] > 0 && io[2] > 0 && io[3] > 0)) return fail("static box sides must be positive");
    s.geom = dCreateBox(space_, io[1], io[2], io[3]);
    dGeomSetPosition(s.geom, io[5], io[6], io[7]);
  } else if (kind == SIM_STATIC_PLANE) {
    s.geom = dCreatePlane(space_, io[1], io[2], io[3], io[4]);
  } else if (kind == SIM_STATIC_HEIGHTFIELD) {
    const double width = io[1], depth = io[2], thickness = io[10];
    const int columns = static_cast<int>(io[3]), rows = static_cast<int>(io[4]);
    if (!(width > 0 && depth > 0 && thickness > 0)) return fail("height field width, depth and thickness must be positive");
    if (columns < 2 || rows < 2 || static_cast<size_t>(columns) * rows > build_.size())
      return fail("height field needs 2 to " + std::to_string(SIM_BUILD_DOUBLES) + " samples, at least 2 a side");
    double lo = build_[0], hi = build_[0];
    for (int i = 0; i < columns * rows; ++i) {
      if (!std::isfinite(build_[i])) return fail("height field sample " + std::to_string(i) + " is not a number");
      lo = std::min(lo, build_[i]);
      hi = std::max(hi, build_[i]);
    }
    s.heights = dGeomHeightfieldDataCreate();
    // ODE's height field lies in its local XZ plane with heights along local Y, centred on its
    // position: sample (column c, row r) at x = -width/2 + c * width/(columns-1), likewise z. It
    // copies the samples, so the build buffer is free for the next static.
    dGeomHeightfieldDataBuildDouble(s.heights, build_.data(), 1, width, depth, columns, rows, 1.0, 0.0, thickness, 0);
    dGeomHeightfieldDataSetBounds(s.heights, lo - thickness, hi);
    s.geom = dCreateHeightfield(space_, s.heights, 1);
    dGeomSetPosition(s.geom, io[5], io[6], io[7]);
  } else if (kind == SIM_STATIC_MESH) {
    const int nv = static_cast<int>(io[1]), nt = static_cast<int>(io[2]);
    if (nv < 3 || nt < 1 || 3 * static_cast<size_t>(nv + nt) > build_.size())
      return fail("a mesh needs at least 3 vertices and 1 triangle, and fits " + std::to_string(SIM_BUILD_DOUBLES) + " numbers");
    s.vertices.assign(build_.begin(), build_.begin() + 3 * nv);
    for (double v : s.vertices)
      if (!std::isfinite(v)) return fail("a mesh vertex is not a number");
    s.triangles.resize(3 * static_cast<size_t>(nt));
    for (int i = 0; i < 3 * nt; ++i) {
      const double index = build_[3 * nv + i];
      if (!(index >= 0 && index < nv && index == std::floor(index)))
        return fail("mesh triangle " + std::to_string(i / 3) + " has a vertex index out of range");
      s.triangles[i] = static_cast<dTriIndex>(index);
    }
    // ODE (OPCODE) reads the vertices and indices in place, so the static keeps them.
    s.mesh = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildDouble(s.mesh, s.vertices.data(), 3 * sizeof(double), nv, s.triangles.data(), 3 * nt,
                                3 * sizeof(dTriIndex));
    s.geom = dCreateTriMesh(space_, s.mesh, nullptr, nullptr, nullptr);
    dGeomSetPosition(s.geom, io[5], io[6], io[7]);
  } else {
    return fail("static shape must be a box, a plane, a height field or a mesh");
  }
  s.mu = io[8];
  s.surface = static_cast<int>(io[9]);
  if (s.surface < -1 || s.surface >= SIM_MAX_SURFACES) return fail("static surface out of range");
  dGeomSetCategoryBits(s.geom, kStaticCategory);
  dGeomSetCollideBits(s.geom, kCharacterCategory);
  dGeomSetData(s.geom, reinterpret_cast<void*>(static_cast<intptr_t>(-1 - static_cast<int>(statics_.size()))));
  // Moved, not copied: a mesh's vectors keep the buffers ODE points into.
  statics_.push_back(std::move(s));
  return static_cast<int>(statics_.size()) - 1;
}

int Simulation::addContactMaterial() {
  if (!world_ || finalized_) return fail("contact materials must be added between sim_begin and sim_finalize");
  const int material = static_cast<int>(io[0]), surface = static_cast<int>(io[1]);
  if (material < 0 || material >= SIM_MAX_MATERIALS || surface < 0 || surface >= SIM_MAX_SURFACES)
    return fail("contact material: material or surface out of range");
  ContactMaterial c;
  c.set = true;
  c.muAlong = io[2];
  c.muAcross = io[3];
  c.axis = {io[4], io[5], io[6]};
  c.softErp = io[7];
  c.softCfm = io[8];
  const double len = length(c.axis);
  if (!(c.muAlong >= 0 && c.muAcross >= 0)) return fail("contact material: friction must not be negative");
  if (!(std::fabs(len - 1) < 1e-6)) return fail("contact material: the axis must be a unit vector");
  if (!(c.softErp >= 0 && c.softErp <= 1 && c.softCfm >= 0)) return fail("contact material: soft ERP in [0, 1], CFM >= 0");
  materials_[material * SIM_MAX_SURFACES + surface] = c;
  return 0;
}

int Simulation::setContactEdge() {
  if (!world_ || finalized_) return fail("contact edges must be set between sim_begin and sim_finalize");
  const int material = static_cast<int>(io[0]), surface = static_cast<int>(io[1]);
  if (material < 0 || material >= SIM_MAX_MATERIALS || surface < 0 || surface >= SIM_MAX_SURFACES)
    return fail("contact edge: material or surface out of range");
  ContactMaterial& c = materials_[material * SIM_MAX_SURFACES + surface];
  if (!c.set) return fail("contact edge: add the contact material first");
  c.up = {io[2], io[3], io[4]};
  c.holdMu = io[5];
  c.blendFrom = io[6];
  c.blendTo = io[7];
  c.catchSlip = io[8];
  c.catchAngle = io[9];
  c.catchMu = io[10];
  if (!(std::fabs(length(c.up) - 1) < 1e-6) || std::fabs(dot(c.up, c.axis)) > 1e-6)
    return fail("contact edge: the up axis must be a unit vector across the material's axis");
  if (!(c.holdMu >= 0 && c.catchMu >= 0 && c.catchSlip >= 0 && c.catchAngle >= 0))
    return fail("contact edge: friction, slip and angle must not be negative");
  if (!(c.blendFrom >= 0 && c.blendTo > c.blendFrom)) return fail("contact edge: the blend needs 0 <= from < to");
  c.edged = true;
  anyEdge_ = true;
  return 0;
}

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

int Simulation::setStabilizer() {
  if (!world_ || finalized_) return fail("the stabilizer must be set between sim_begin and sim_finalize");
  const int body = static_cast<int>(io[0]);
  if (body < 0 || body >= static_cast<int>(bodies_.size())) return fail("stabilizer: body out of range");
  if (!(io[1] >= 0 && io[2] >= 0 && io[3] > 0)) return fail("stabilizer: gains must not be negative and the torque bound positive");
  stabilizer_ = StabilizerConfig{true, body, io[1], io[2], io[3]};
  return 0;
}

int Simulation::enableStabilizer(int on) {
  if (!finalized_) return fail("sim_finalize was not called");
  if (on && !stabilizer_.configured) return fail("the scene has no stabilizer");
  ctl_.stabilizerOn = on ? 1 : 0;
  return 0;
}

void Simulation::applyStabilizer() {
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
  if (mag > stabilizer_.maxTorque) torque = torque * (stabilizer_.maxTorque / mag);
  dBodyAddTorque(b.id, torque.x, torque.y, torque.z);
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
  touchdownState_ = TouchdownState{};
  edgeState_ = EdgeState{};
  std::fill(std::begin(channels_), std::end(channels_), 0.0);
  applyChannels();
  blowUp_[0] = blowUp_[1] = blowUp_[2] = 0;
  dRandSetSeed(0);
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

int Simulation::setBalance() {
  if (!finalized_) return fail("sim_finalize was not called");
  if (io[0] != 0 && !balance_.configured) return fail("this character has no balance controller");
  ctl_.balanceEnabled = io[0] != 0;
  ctl_.balanceForward = io[1];
  ctl_.balanceLateral = io[2];
  return 0;
}

int Simulation::setGainScale() {
  if (!finalized_) return fail("sim_finalize was not called");
  for (size_t i = 0; i < dofs_.size(); ++i)
    if (!std::isnan(io[i])) dofs_[i].gainScale = io[i];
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

Quat Simulation::bodyQuat(int i) const {
  const dReal* q = dBodyGetQuaternion(bodies_[i].id);
  return {q[0], q[1], q[2], q[3]};
}
Vec3 Simulation::bodyPos(int i) const { return toVec(dBodyGetPosition(bodies_[i].id)); }
Vec3 Simulation::bodyAngVel(int i) const { return toVec(dBodyGetAngularVel(bodies_[i].id)); }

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

double Simulation::balanceOffset() {
  if (!ctl_.balanceEnabled) return 0;
  const BalanceConfig& c = balance_;
  // Heading: the heading body's forward (+Z) axis, flattened onto the ground (or in its own plane).
  Vec3 fwd = rotate(bodyQuat(c.headingBody), {0, 0, 1});
  if (!c.inHeadingPlane) fwd.y = 0;
  const double len = length(fwd);
  if (len < 1e-6) return 0;
  fwd = fwd * (1.0 / len);
  double mass = 0;
  Vec3 com, vel;
  for (const Body& b : bodies_) {
    mass += b.def.mass;
    com = com + toVec(dBodyGetPosition(b.id)) * b.def.mass;
    vel = vel + toVec(dBodyGetLinearVel(b.id)) * b.def.mass;
  }
  com = com * (1.0 / mass);
  vel = vel * (1.0 / mass);
  const Vec3 support = (bodyPos(c.supportL) + bodyPos(c.supportR)) * 0.5;
  const double error = dot(com - support, fwd) - (drives_.empty() ? ctl_.balanceForward : ctl_.balanceForward + channelBalanceForward_);
  const double offset = c.kp * error + c.kd * dot(vel, fwd);
  return std::max(-c.maxOffset, std::min(c.maxOffset, offset));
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

// dSpaceCollide reports candidate pairs in the order of the space's geom list, and that order
// depends on the history of which geoms moved when (a restored snapshot dirties them in another
// order than a step does). Contact rows reach the solver in creation order, so pairs are collected
// here and turned into contacts sorted by body index: the same state always gives the same rows.
void Simulation::nearCallback(void* data, dGeomID a, dGeomID b) {
  Simulation* sim = static_cast<Simulation*>(data);
  const intptr_t ia = reinterpret_cast<intptr_t>(dGeomGetData(a));
  const intptr_t ib = reinterpret_cast<intptr_t>(dGeomGetData(b));
  if (ia < 0 && ib < 0) return;  // two statics
  // Segments joined by a joint overlap at the joint by design: they never touch each other.
  if (ia >= 0 && ib >= 0 && (sim->jointed_[ia] >> ib & 1u)) return;
  if (sim->pairCount_ >= sim->pairs_.size()) return;  // cannot happen: sized for every pair at finalize
  // Canonical order within the pair: character bodies by index, then statics by index.
  const int ka = ia >= 0 ? static_cast<int>(ia) : SIM_MAX_BODIES + static_cast<int>(-1 - ia);
  const int kb = ib >= 0 ? static_cast<int>(ib) : SIM_MAX_BODIES + static_cast<int>(-1 - ib);
  sim->pairs_[sim->pairCount_++] = ka < kb ? Pair{ka, kb, a, b} : Pair{kb, ka, b, a};
}

// The edge model for one contact of an edged material (a board or ski on snow). Returns the
// direction friction holds along (fdir1) and sets mu across it:
// - flat, mu across is the material's (the board skids); rolled onto an edge by `blendFrom` to
//   `blendTo`, it rises smoothly to the hold value (a Coulomb mu of 1 could not hold a carve: the
//   hold stands in for a lateral constraint capped by the snow's shear strength);
// - on edge, the direction follows the sidecut: at a distance s along the board from its centre it
//   turns by s / (R cos(edge angle)) toward the lowered edge, so a rigid board that slips nowhere
//   turns on a radius of R cos(edge angle), as a pressed-in sidecut carves;
// - sliding sideways toward the lowered edge (it leads, and digs in) faster than `catchSlip` with
//   more than `catchAngle` of roll is a caught edge: mu across jumps to the catch value and stays
//   there while the edge is dug in, so the board pivots on that edge and throws the rider. The
//   first catch is recorded (sim_edge_ptr) and switches the stabilizer off, so the fall is not
//   propped up.
Vec3 Simulation::edgeContact(const ContactMaterial& m, int body, const dContactGeom& g, Vec3 n, Vec3 along, Vec3 up,
                             Vec3 alongInPlane, double& muAcross) {
  const Vec3 lateral = cross(n, alongInPlane);  // unit: both factors are unit and orthogonal
  const double roll = std::atan2(dot(up, lateral), dot(up, n));  // > 0: the +lateral edge is the lower
  const double angle = std::fabs(roll);
  const Vec3 low = roll >= 0 ? lateral : lateral * -1.0;  // toward the lowered edge
  dVector3 v;
  dBodyGetPointVel(bodies_[body].id, g.pos[0], g.pos[1], g.pos[2], v);
  const double slip = dot(Vec3{v[0], v[1], v[2]}, low);  // > 0: sliding toward the lowered edge
  const double side = dot(low, cross(along, up)) >= 0 ? 1.0 : -1.0;  // which edge is down, in the body's terms
  double* out = edgeState_.out;
  if (!edgeSeen_) {
    edgeSeen_ = true;
    out[SIM_EDGE_ANGLE] = side * angle;  // low points to the +1 edge exactly when side is +1
    out[SIM_EDGE_SLIP] = side * slip;
  }
  const double pi = 3.14159265358979323846;
  // Once dug in, the edge stays in (it pins the board, so its slip falls to nothing) until the
  // board rolls back off it or slides away from it.
  const bool dug = out[SIM_EDGE_DUG] != 0;
  if (angle < 0.5 * pi && (dug ? angle > 0.5 * m.catchAngle && slip > -0.05 : angle > m.catchAngle && slip > m.catchSlip)) {
    muAcross = m.catchMu;
    if (!edgeCaught_) {
      edgeCaught_ = true;
      if (out[SIM_EDGE_CATCH_TIME] < 0) out[SIM_EDGE_CATCH_SIDE] = side;
    }
    return alongInPlane;
  }
  double w = std::max(0.0, std::min(1.0, (angle - m.blendFrom) / (m.blendTo - m.blendFrom)));
  w = w * w * (3 - 2 * w);
  muAcross = m.muAcross + w * (m.holdMu - m.muAcross);
  const double sidecut = bodies_[body].def.sidecut;
  if (!(sidecut > 0 && w > 0 && angle < 0.5 * pi)) return alongInPlane;
  const Vec3 centre = toVec(dBodyGetPosition(bodies_[body].id));
  const double s = dot(Vec3{g.pos[0], g.pos[1], g.pos[2]} - centre, along);
  const double turn = w * s / (sidecut * std::cos(angle));
  return alongInPlane * std::cos(turn) + low * std::sin(turn);
}

void Simulation::collide() {
  pairCount_ = 0;
  edgeSeen_ = false;
  edgeCaught_ = false;
  dSpaceCollide(space_, this, &Simulation::nearCallback);
  std::sort(pairs_.begin(), pairs_.begin() + pairCount_,
            [](const Pair& x, const Pair& y) { return x.first != y.first ? x.first < y.first : x.second < y.second; });
  for (size_t p = 0; p < pairCount_; ++p) {
    const Pair& pair = pairs_[p];
    dContactGeom geoms[kMaxContactsPerPair];
    const int n = dCollide(pair.geomA, pair.geomB, kMaxContactsPerPair, geoms, sizeof(dContactGeom));
    if (n <= 0) continue;
    const bool self = pair.second < SIM_MAX_BODIES;  // the first is always a body
    const dBodyID bodyA = bodies_[pair.first].id;
    const dBodyID bodyB = self ? bodies_[pair.second].id : nullptr;
    double mu, erp, cfm;
    const ContactMaterial* material = nullptr;
    if (self) {
      mu = self_.mu;
      erp = self_.softErp;
      cfm = self_.softCfm;
    } else {
      // Touch flags record contact with the surroundings only (the judges read them).
      bodies_[pair.first].touching = true;
      const Static& st = statics_[pair.second - SIM_MAX_BODIES];
      const int row = bodies_[pair.first].def.material;
      if (row >= 0 && st.surface >= 0 && materials_[row * SIM_MAX_SURFACES + st.surface].set)
        material = &materials_[row * SIM_MAX_SURFACES + st.surface];
      mu = material ? material->muAcross : st.mu;
      if (touchdown_.enabled && (touchdown_.landing >> pair.first & 1u))
        for (int i = 0; i < n; ++i) {
          // ODE's normal points from the second geom (the static) into the first: up, out of the ground.
          touchdownState_.normal[0] += geoms[i].normal[0];
          touchdownState_.normal[1] += geoms[i].normal[1];
          touchdownState_.normal[2] += geoms[i].normal[2];
        }
      erp = material ? material->softErp : contactErp_;
      cfm = material ? material->softCfm : contactCfm_;
    }
    // An anisotropic material's axis in the world (its direction in each contact plane follows).
    Vec3 along, up;
    if (material) {
      const dReal* R = dBodyGetRotation(bodyA);
      const auto toWorld = [R](Vec3 a) {
        return Vec3{R[0] * a.x + R[1] * a.y + R[2] * a.z, R[4] * a.x + R[5] * a.y + R[6] * a.z,
                    R[8] * a.x + R[9] * a.y + R[10] * a.z};
      };
      along = toWorld(material->axis);
      if (material->edged) up = toWorld(material->up);
    }
    for (int i = 0; i < n; ++i) {
      dContact c;
      std::memset(&c, 0, sizeof(c));
      c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c.surface.mu = mu;
      c.surface.soft_erp = erp;
      c.surface.soft_cfm = cfm;
      if (material) {
        // mu along the axis projected into the contact plane, mu2 across it. With the axis along
        // the normal (a ski on its tip) there is no "along": the across value holds both ways.
        const Vec3 normal{geoms[i].normal[0], geoms[i].normal[1], geoms[i].normal[2]};
        const Vec3 inPlane = along - normal * dot(along, normal);
        const double len = length(inPlane);
        if (len > 1e-6) {
          c.surface.mode |= dContactMu2 | dContactFDir1;
          c.surface.mu = material->muAlong;
          c.surface.mu2 = material->muAcross;
          Vec3 dir{inPlane.x / len, inPlane.y / len, inPlane.z / len};  // divided, as before the edge model: the same bits
          if (material->edged) dir = edgeContact(*material, pair.first, geoms[i], normal, along, up, dir, c.surface.mu2);
          c.fdir1[0] = dir.x;
          c.fdir1[1] = dir.y;
          c.fdir1[2] = dir.z;
        }
      }
      c.geom = geoms[i];
      dJointID joint = dJointCreateContact(world_, contacts_, &c);
      dJointAttach(joint, bodyA, bodyB);
    }
  }
}

int Simulation::step(int count) {
  if (!finalized_) return SIM_STATUS_NOT_READY;
  for (int s = 0; s < count && ctl_.status == SIM_STATUS_OK && !runEnded(); ++s) {
    for (Body& b : bodies_) b.touching = false;
    applyJointServos();
    if (water_.enabled) applyWater();
    if (air_.enabled) applyAir();
    if (ctl_.stabilizerOn) applyStabilizer();
    updateGrips();
    collide();
    if (solverIterations_ > 0) dWorldQuickStep(world_, dt_);
    else dWorldStep(world_, dt_);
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
      if (edgeCaught_ && edgeState_.out[SIM_EDGE_CATCH_TIME] < 0) {
        edgeState_.out[SIM_EDGE_CATCH_TIME] = ctl_.time;
        ctl_.stabilizerOn = 0;
      }
    }
  }
  return status();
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

static_assert(sizeof(ControllerState) == 11 * sizeof(double) + 6 * sizeof(int32_t), "no padding");
static_assert(sizeof(GripState) == 6 * sizeof(double) + 2 * sizeof(int32_t), "no padding");
static_assert(SIM_MAX_BODIES <= 32, "body masks are 32 bits");

}  // namespace airtime
