// The simulation: one ODE world holding one character, its static surroundings and media.
// Everything that happens inside a step lives here: PD servos, pose interpolation, the balance
// controller, contacts and contact materials, water and air forces, the sensors (the entry metric,
// touchdown) and blow-up detection.
#pragma once
#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "airtime_sim.h"
#include "vecmath.h"

namespace airtime {

struct BodyDef {
  int shape = 0;
  double dims[3] = {0, 0, 0};
  double mass = 0;
  Vec3 inertia;   // principal moments, body frame
  Vec3 zeroPos;   // centre of mass in the zero pose (feet on y = 0, facing +Z)
  Quat zeroRot;   // orientation in the zero pose: identity but for a splayed leg or an angled foot
  bool rotated = false;  // zeroRot is not the identity (the identity path stays bit for bit as before)
  bool collides = true;
  double cdNormal = 1.0, cdAxial = 0.2;
  int material = -1;  // contact material row, -1 none
  double sidecut = 0; // a board's or ski's sidecut radius (m), 0 for none: its edge carves an arc
};

struct Body {
  BodyDef def;
  dBodyID id = nullptr;
  dGeomID geom = nullptr;
  // Water sampling along the body's long axis (local frame).
  Vec3 localAxis{0, 1, 0};
  double halfSpan = 0;    // half the length sampled
  double radius = 0;      // cross-section radius used for areas and partial submersion
  double volume = 0;
  bool touching = false;
};

struct Dof {
  Vec3 axis;          // unit axis in the zero-pose frame (parent and child frames agree there)
  int childAxis = 0;  // 0, 1, 2: which body-frame axis |axis| is
  double lo = 0, hi = 0, kp = 0, kd = 0;
  // Target interpolation state (part of snapshots).
  double from = 0, to = 0, elapsed = 0, duration = 0;
  double gainScale = 1;
  double current() const {
    if (duration <= 0 || elapsed >= duration) return to;
    return from + (to - from) * (elapsed / duration);
  }
};

struct Joint {
  int kind = 0, parent = -1, child = -1;
  int firstDof = 0, dofCount = 0;
  double torqueLimit = 0;
  Vec3 anchor;
  // The child's orientation relative to the parent in the zero pose (conj(parent) * child); the
  // dof angles are measured from it. Identity, and skipped, unless a body is rotated at rest.
  Quat rest;
  bool hasRest = false;
  dJointID id = nullptr;
  dJointID motor = nullptr;  // user-mode AMotor: one row per dof, the PD servo
};

// A mesh's or a height field's highest point over each cell of a grid on x and z (world): a body
// whose bounding box lies above every cell it spans cannot touch it, so collide() skips that pair's
// narrow phase (which would find nothing: the contacts are the same, only the call is saved).
struct TopGrid {
  static constexpr double kCell = 0.5;  // m
  double x0 = 0, z0 = 0;
  int nx = 0, nz = 0;                   // 0: no grid
  std::vector<double> top;              // nx * nz, -infinity where no triangle reaches
  void build(const std::vector<double>& vertices, const std::vector<dTriIndex>& triangles, const double offset[3]);
  bool below(const dReal aabb[6]) const;  // every cell the box spans tops out under its bottom
  // The first and the last cell a span [lo, hi] from `origin` covers, within the grid's `count`
  // cells (a span past the grid covers only the cells it overlaps; none when wholly outside).
  static int firstCell(double lo, double origin) { return std::max(0, static_cast<int>(std::floor((lo - origin) / kCell))); }
  static int lastCell(double hi, double origin, int count) { return std::min(count - 1, static_cast<int>(std::floor((hi - origin) / kCell))); }
};

struct Static {
  dGeomID geom = nullptr;
  dHeightfieldDataID heights = nullptr;  // owned; height fields only
  dTriMeshDataID mesh = nullptr;         // owned; meshes only
  std::vector<double> vertices;          // a mesh's data: ODE reads these in place
  std::vector<dTriIndex> triangles;
  TopGrid tops;                          // meshes and height fields
  double mu = 1;
  int surface = -1;  // contact material column, -1 none
};

// Friction and give between one body material and one surface: a ski on snow grips across its
// length and slides along it.
struct ContactMaterial {
  bool set = false;
  double muAlong = 0, muAcross = 0;
  Vec3 axis{0, 0, 1};  // body frame
  double softErp = 0.2, softCfm = 1e-5;
  // The edge model (sim_set_contact_edge): a board rolled onto its edge holds across.
  bool edged = false;
  Vec3 up{0, 1, 0};             // the base's normal, body frame
  double holdMu = 0;            // mu across once fully on edge
  double blendFrom = 0, blendTo = 0;  // edge angles (rad) over which mu across goes from flat to hold
  double catchSlip = 0, catchAngle = 0;  // the leading edge catches past this slip (m/s) and roll (rad)
  double catchMu = 0;           // mu across while an edge catches
};

// What the edge model saw (sim_edge_ptr): the first catch, and the last step's edge angle and slip.
struct EdgeState {
  double out[SIM_EDGE_COUNT] = {-1, 0, 0, 0, 0, 0};
};

// Contact between two of the character's own segments that no joint connects.
struct SelfCollisionConfig {
  bool enabled = false;
  double mu = 0.5, softErp = 0.2, softCfm = 1e-4;
};

// A grip: two body points joined by a ball joint while an action holds it and once the points have
// come within reach (hands clasped overhead for a water entry, a hand on the board for a grab).
// The joint exists from finalize on, disabled until it engages, so the world's joint order (and
// with it the solver's) never depends on when grips engaged.
struct Grip {
  int bodyA = -1, bodyB = -1;
  Vec3 pointA, pointB;  // body frames, relative to the centre of mass
  double reach = 0;
  dJointID joint = nullptr;
};

struct WaterConfig {
  bool enabled = false;
  double surfaceY = 0, density = 1000, dragScale = 1, angularDamping = 0;
  int axisFromA = -1, axisFromB = -1, axisTo = -1;
  std::vector<int> upperBody;
};

struct AirConfig {
  bool enabled = false;
  double density = 1.2;
  Vec3 wind;
};

struct StabilizerConfig {
  bool configured = false;
  int kind = SIM_STABILIZER_UPRIGHT;
  int body = -1;
  double kp = 0, kd = 0, bound = 0;
  bool onAtReset = false;
  bool apparent = false;  // the lean kind: lean from the apparent vertical (gravity less acceleration)
  bool followBalance = false;  // the lean kind: held leaning toward the balance target, not upright
  // The lean kind: the ankles (a point fixed in each foot: its joint's anchor), the board's axis.
  int footL = -1, footR = -1, board = -1;
  Vec3 ankleL, ankleR, boardAxis;
};

struct BalanceConfig {
  bool configured = false;
  int ankleDofL = -1, ankleDofR = -1;
  double kp = 0, kd = 0, maxOffset = 0;
  int headingBody = 0, supportL = -1, supportR = -1;
  // Forward is the heading body's +Z flattened onto the ground (a standing body), or as it stands
  // (a board: the centre of mass is then held over the board in its own plane, on a pipe's wall too).
  bool inHeadingPlane = false;
};

// Everything a snapshot holds beyond ODE's bodies.
struct ControllerState {
  // Doubles first, then an even number of int32s: no padding, so snapshot bytes are all defined.
  double time = 0;
  double balanceForward = 0, balanceLateral = 0;
  double metrics[8] = {-1, -1, 0, 0, 0, 0, 0, 0};
  // The lean stabilizer's apparent vertical: the centre of mass's velocity a step ago and its
  // acceleration, low-passed (unused, and zero, otherwise).
  double comVelocity[3] = {0, 0, 0};
  double comAcceleration[3] = {0, 0, 0};
  double stabilizerForce[3] = {0, 0, 0};  // the force it applied in the step before
  int32_t steps = 0;
  int32_t status = 0;
  int32_t balanceEnabled = 0;
  int32_t touchedWater = 0;
  int32_t upperSubmerged = 0;
  int32_t stabilizerOn = 0;
};

// The touchdown sensor's configuration; its state (TouchdownState) is in snapshots when set.
struct TouchdownConfig {
  bool enabled = false;
  int axisFromA = -1, axisFromB = -1, axisTo = -1;
  double minAir = 0.3, window = 1;
  uint32_t landing = 0;  // body i: bit i
};

// Doubles only: the sensor outputs (sim_sensor_ptr), the start of the current contact-free
// stretch (-1 while touching), and the contact normal summed under the landing bodies this step.
struct TouchdownState {
  double out[SIM_SENSOR_COUNT] = {-1, 0, 0, 0, 0, 0, 0, 0};
  double airSince = -1;
  double normal[3] = {0, 0, 0};
  double momentum[3] = {0, 0, 0};  // the character's linear momentum after the last step
  double force[3] = {0, 0, 0};     // the surroundings' force on it, low-passed (kImpactTimeConstant)
};

// One continuous channel's effect: gain * value on a dof's target or on the balance target.
struct ChannelDrive {
  int channel = 0, kind = SIM_CHANNEL_DRIVE_DOF, dof = -1;
  double gainUp = 0, gainDown = 0;  // for values above and below 0
};

// A grip's state in snapshots: doubles first (the joint's anchors in each body frame), then flags.
struct GripState {
  double anchorA[3] = {0, 0, 0}, anchorB[3] = {0, 0, 0};
  int32_t held = 0;
  int32_t engaged = 0;
};

class Simulation {
 public:
  Simulation();
  ~Simulation();

  double io[512] = {};
  std::string lastError;

  int begin();
  int addBody();
  int addJoint();
  int addStatic();
  int addContactMaterial();
  int setContactEdge();
  Vec3 edgeContact(const ContactMaterial& m, int body, const dContactGeom& g, Vec3 n, Vec3 along, Vec3 up, Vec3 alongInPlane,
                   double& muAcross);
  double* edge() { return edgeState_.out; }
  double* stabilizerOut() { return stabilizerOut_; }
  double* buildData() { return build_.empty() ? nullptr : build_.data(); }
  int setWater();
  int setAir();
  int setBalanceConfig();
  int setSelfCollision();
  int setTouchdownSensor();
  int setStabilizer();
  int setRunEnd();
  // Derived from the sensors' state (already in snapshots), so a restored run ends on the same step.
  bool runEnded() const;
  int enableStabilizer(int on);
  double* sensors() { return touchdownState_.out; }
  int setProbe(int on);
  int setProfile(int on, int split);
  double* profile() { return profile_; }
  void writeProbe();
  double* probe() { return probe_; }
  int addGrip();
  int addChannelDrive();
  int setChannels();
  double* channels() { return channels_; }
  int finalize();

  int reset();
  int setTargets();
  int setBalance();
  int setGainScale();
  int setGrips();
  int step(int count);

  void writeFrame();
  void writeState();
  void writeDofAngles();
  int snapshotSize() const { return static_cast<int>(snapshot_.size()); }
  unsigned char* snapshotPtr() { return snapshot_.data(); }
  int saveSnapshot();
  int loadSnapshot();
  const char* stateHash();

  bool ready() const { return finalized_; }
  int status() const { return !finalized_ ? 2 : ctl_.status != 0 ? ctl_.status : runEnded() ? SIM_STATUS_RUN_ENDED : 0; }
  double time() const { return ctl_.time; }
  int stepCount() const { return ctl_.steps; }
  int bodyCount() const { return static_cast<int>(bodies_.size()); }
  int dofCount() const { return static_cast<int>(dofs_.size()); }
  int gripCount() const { return static_cast<int>(grips_.size()); }
  int gripEngaged(int i) const { return i >= 0 && i < gripCount() && gripState_[i].engaged ? 1 : 0; }

  float* frame() { return frame_.data(); }
  double* state() { return state_.data(); }
  int* touch() { return touch_.data(); }
  int touchingCount() const {
    int n = 0;
    for (const Body& b : bodies_) n += b.touching ? 1 : 0;
    return n;
  }
  int touchingMask() const {
    int mask = 0;
    for (size_t i = 0; i < bodies_.size(); ++i) mask |= bodies_[i].touching ? 1 << i : 0;
    return mask;
  }
  double* dofAngles() { return dofAngles_.data(); }
  double* dofTargets() { return dofTargets_.data(); }
  double* metrics() { return ctl_.metrics; }
  double* blowUpInfo() { return blowUp_; }

 private:
  void destroyWorld();
  int fail(const std::string& message);
  void applyJointServos();
  void applyWater();
  void applyAir();
  void applyUprightTorque();
  void applyLeanForce();
  void trackComAcceleration();
  double centreOfMass(Vec3& com, Vec3& vel) const;
  void updateGrips();
  void engageGrip(int i, bool on);
  void updateMetrics(double dt);
  void updateTouchdown();
  double verticalExtent(const Body& b, int side) const;
  bool checkBlownUp();
  bool blowUp(int reason, size_t body, double value);
  double balanceOffset();
  Quat bodyQuat(int index) const;
  Vec3 bodyPos(int index) const;
  Vec3 bodyAngVel(int index) const;
  void jointAngles(const Joint& joint, double* out) const;
  // The child against the parent, from the joint's rest (zero-pose) orientation: in the child's frame.
  Quat relativeToRest(const Joint& j) const {
    const Quat rel = conjugate(bodyQuat(j.parent)) * bodyQuat(j.child);
    return j.hasRest ? conjugate(j.rest) * rel : rel;
  }
  static void nearCallback(void* data, dGeomID a, dGeomID b);
  void collide();
  template <bool kLoad>
  void transferState(size_t& at);

  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  double dt_ = 0.001, gravityY_ = -9.81, contactErp_ = 0.2, contactCfm_ = 1e-5, maxSpeed_ = 200;
  double jointErp_ = 0.2;
  int solverIterations_ = 0;  // 0: dWorldStep (direct); n: dWorldQuickStep with n iterations
  bool finalized_ = false;
  Vec3 zeroCom_;  // whole-body CoM offset in the zero pose; placement puts the feet, not the CoM

  std::vector<Body> bodies_;
  std::vector<Joint> joints_;
  std::vector<Dof> dofs_;
  std::vector<Static> statics_;
  std::vector<ContactMaterial> materials_;  // SIM_MAX_MATERIALS x SIM_MAX_SURFACES, row-major
  std::vector<dJointID> fixedJoints_;
  std::vector<std::pair<int, int>> fixedPairs_;  // parent, child
  std::vector<double> build_;                   // sim_build_ptr()
  WaterConfig water_;
  AirConfig air_;
  StabilizerConfig stabilizer_;
  double stabilizerOut_[SIM_STABILIZER_COUNT] = {0, 0, 0, 0, 0, 0};
  int runEndRule_ = SIM_RUN_END_NONE;
  int runEndDelaySteps_ = 0;
  BalanceConfig balance_;
  SelfCollisionConfig self_;
  TouchdownConfig touchdown_;
  TouchdownState touchdownState_;
  // Per body, a bit per body index joined to it by a joint (never in self-contact).
  std::vector<uint32_t> jointed_;
  std::vector<Grip> grips_;
  std::vector<GripState> gripState_;
  // Candidate collision pairs of the current step, in canonical order (see collide()).
  struct Pair {
    int first = 0, second = 0;  // body index, then body index or SIM_MAX_BODIES + static index
    dGeomID geomA = nullptr, geomB = nullptr;
  };
  std::vector<Pair> pairs_;
  size_t pairCount_ = 0;
  ControllerState ctl_;
  // Continuous channels: their values (in snapshots once a drive exists) and, derived from them,
  // the offsets each dof's target and the balance target get (recomputed on set and on load).
  std::vector<ChannelDrive> drives_;
  double channels_[SIM_MAX_CHANNELS] = {};
  std::vector<double> channelDofOffset_;
  double channelBalanceForward_ = 0;
  void applyChannels();

  std::vector<float> frame_;
  std::vector<double> state_;
  std::vector<int> touch_;
  std::vector<double> dofAngles_, dofTargets_;
  std::vector<unsigned char> snapshot_;
  char hash_[17] = {};
  double blowUp_[3] = {0, 0, 0};  // SIM_BLOWUP_* reason, body index, speed or spin
  EdgeState edgeState_;  // in snapshots once a contact material has an edge
  bool anyEdge_ = false;
  bool edgeSeen_ = false, edgeCaught_ = false;  // within one step's collide
  // The probe (probe.cpp): off, nothing here is touched; on, collide() gives the step's first
  // contacts with the surroundings a feedback slot, read back before the contact group is emptied.
  bool probeOn_ = false;
  int probeContacts_ = 0;
  dJointFeedback probeFeedback_[SIM_PROBE_MAX_CONTACTS] = {};
  double probe_[SIM_PROBE_COUNT] = {};
  void probeContact(int body, const dContactGeom& g, dJointID joint);
  void readProbeForces();
  // The profile (sim_set_profile): off, step() reads no clock.
  bool profileOn_ = false, profileSplit_ = false;
  double profile_[SIM_PROFILE_COUNT] = {};
  void solveOnceForProfile();
};

}  // namespace airtime
