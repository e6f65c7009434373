// Airtime's simulation core: the C ABI shared by the WebAssembly module and the native build.
//
// Ownership and data flow
// - One module instance holds one simulation. C++ owns every buffer named below; TypeScript reads and
//   writes them through heap views made from the returned pointers. The module is built with a fixed
//   heap (no memory growth), so a view stays valid for the life of the instance.
// - Arguments too wide for a call travel through the "io" mailbox: TS writes doubles at sim_io_ptr()
//   and then calls the function that reads them (sim_add_body, sim_add_joint, ...). Each function's
//   comment gives its io layout. The layouts are mirrored in web/src/sim/abi.ts.
// - Conventions: SI units, radians, Y up, gravity along -Y. Quaternions cross the ABI as (x, y, z, w)
//   (three.js order); ODE's own (w, x, y, z) never leaves C++.
// - Nothing here allocates after sim_finalize(): stepping, frames, snapshots and metrics reuse
//   buffers sized at finalize time.
#ifndef AIRTIME_SIM_H
#define AIRTIME_SIM_H

#ifdef __cplusplus
extern "C" {
#endif

#define SIM_ABI_VERSION 9
#define SIM_IO_DOUBLES 512
#define SIM_MAX_BODIES 24
#define SIM_MAX_JOINTS 24
#define SIM_MAX_DOFS 72
#define SIM_MAX_STATICS 32
#define SIM_MAX_GRIPS 8
#define SIM_MAX_MATERIALS 8     /* body materials (contact material rows) */
#define SIM_MAX_SURFACES 16     /* static surfaces (contact material columns) */
#define SIM_BUILD_DOUBLES 65536 /* bulk data for one sim_add_* call (height samples, mesh) */
#define SIM_MAX_CHANNELS 8      /* continuous control channels (a gamepad's sticks) */
#define SIM_MAX_CHANNEL_DRIVES 64

// Frame: per body px py pz qx qy qz qw (floats), for rendering.
#define SIM_FRAME_FLOATS_PER_BODY 7
// State: per body px py pz qx qy qz qw vx vy vz wx wy wz (doubles), world frame, centre of mass.
#define SIM_STATE_DOUBLES_PER_BODY 13

// Shape kinds (io layouts below).
#define SIM_SHAPE_CAPSULE 0 /* radius, length of the cylinder part, along the body's local Y */
#define SIM_SHAPE_BOX 1     /* sx, sy, sz full side lengths */
#define SIM_SHAPE_SPHERE 2  /* radius */
// Static-only kinds.
#define SIM_STATIC_PLANE 3       /* normal x y z, offset */
#define SIM_STATIC_HEIGHTFIELD 4 /* a height per grid sample (sim_add_static) */
#define SIM_STATIC_MESH 5        /* a triangle mesh (sim_add_static) */

// Joint kinds.
#define SIM_JOINT_BALL 0
#define SIM_JOINT_HINGE 1
#define SIM_JOINT_UNIVERSAL 2
#define SIM_JOINT_FIXED 3 /* no dofs: equipment welded to a segment */

// Status bits returned by sim_step and sim_status.
#define SIM_STATUS_OK 0
#define SIM_STATUS_BLOWN_UP 1   /* NaN, or speeds beyond any plausible motion: stepping stopped */
#define SIM_STATUS_NOT_READY 2  /* sim_finalize has not run */
#define SIM_STATUS_RUN_ENDED 4  /* the scene's run-end rule is met: stepping stops there */

// Why stepping stopped (sim_blowup_ptr()[0]); [1] the body, [2] its speed (m/s) or spin (rad/s).
#define SIM_BLOWUP_NONE 0
#define SIM_BLOWUP_NOT_FINITE 1  /* NaN or infinity in a body's position or velocity */
#define SIM_BLOWUP_SPEED 2       /* faster than the scene's speed limit */
#define SIM_BLOWUP_SPIN 3        /* spinning faster than 1000 rad/s */

// Metrics layout (doubles at sim_metrics_ptr()).
#define SIM_METRIC_FIRST_WATER_TOUCH 0   /* time of first water contact, -1 before */
#define SIM_METRIC_UPPER_SUBMERGED 1     /* time the upper body was all under water, -1 before */
#define SIM_METRIC_ENTRY_COST 2          /* integral of body-axis angle from head-down vertical, rad*s */
#define SIM_METRIC_ENTRY_ANGLE_TOUCH 3   /* body-axis angle from head-down vertical at first touch, rad */
#define SIM_METRIC_ENTRY_ANGLE_MEAN 4    /* entry cost / window length, rad */
#define SIM_METRIC_MAX_ENERGY 5          /* largest kinetic energy seen, J (diagnostic) */
#define SIM_METRIC_COUNT 8

int sim_abi_version(void);
double* sim_io_ptr(void);
const char* sim_last_error(void);
// SIM_BUILD_DOUBLES doubles for data too long for io (a height field's samples), read by the next
// sim_add_* call that says so. Valid between sim_begin and sim_finalize.
double* sim_build_ptr(void);

// --- Building a scene. Call sim_begin, then the sim_add_* calls, then sim_finalize. ---

// io: [0] dt, [1] gravity y, [2] contact ERP, [3] contact CFM, [4] blow-up speed limit (m/s),
//     [5] solver: 0 for ODE's direct dWorldStep, n > 0 for dWorldQuickStep with n iterations,
//     [6] joint ERP (how much of a joint's separation is corrected per step).
int sim_begin(void);
// io: [0] shape, [1..3] shape dims, [4] mass, [5..7] inertia diag (body frame),
//     [8..10] position of the centre of mass in the zero pose, [11] collides (0/1),
//     [12] water drag normal Cd, [13] water drag axial Cd, [14] contact material (-1 none),
//     [15..18] orientation in the zero pose, a unit quaternion x y z w (0 0 0 1: none). The body's
//     shape, inertia and the dof axes of the joint whose child it is are in this rotated frame.
//     [19] sidecut radius (m; 0 for none): a board's or ski's edge arc (sim_set_contact_edge).
// Returns the body index, or -1.
int sim_add_body(void);
// io: [0] kind, [1] parent, [2] child, [3..5] anchor (zero pose, world),
//     [6] dof count n (ball 3, universal 2, hinge 1, fixed 0: welded in the zero pose, no servo),
//     then per dof i at 7 + 7*i: axis x y z (a unit body axis of the child, in its zero-pose frame), lo, hi, kp, kd,
//     then at 7 + 7*n: torque limit (N*m, magnitude of the joint torque vector).
// Returns the index of the joint's first dof, or -1.
int sim_add_joint(void);
// io: [0] kind (SIM_SHAPE_BOX, SIM_STATIC_PLANE, SIM_STATIC_HEIGHTFIELD or SIM_STATIC_MESH), [5..7] centre (not for
//     a plane), [8] friction mu, [9] surface (-1 none: the scene's contact ERP/CFM and mu apply).
//     box: [1..3] full sides.  plane: [1..3] unit normal, [4] offset.
//     height field: [1] width along X, [2] depth along Z, [3] columns (samples along X),
//     [4] rows (samples along Z), [10] thickness below the lowest sample; the heights are at
//     sim_build_ptr(), rows * columns doubles, row r (z = -depth/2 + r * depth / (rows - 1)) after
//     row r - 1, each from x = -width/2 to +width/2.
//     mesh: [1] vertex count v, [2] triangle count t; at sim_build_ptr() 3v vertex coordinates
//     (x y z, relative to the centre) then 3t vertex indices, each triangle counter-clockwise seen
//     from the side bodies stand on. The core keeps its own copy.
// Returns the static's index, or -1.
int sim_add_static(void);
// Friction and give between a body material and a static surface (each an index the scene chose).
// io: [0] material, [1] surface, [2] mu along the axis, [3] mu across it, [4..6] the axis in the
//     body's frame (along a ski), [7] soft ERP, [8] soft CFM.  mu is a coefficient of the normal
//     force (ODE's friction pyramid, dContactApprox1), anisotropic through dContactMu2/FDir1.
int sim_add_contact_material(void);
// The edge model of a contact material already added (a board or ski on snow; see edgeContact in
// simulation.cpp): mu across blends from the material's flat value to a hold value as the base
// rolls onto an edge, friction on edge follows the body's sidecut (sim_add_body io[19]), and a
// leading edge dug in while sliding sideways catches.
// io: [0] material, [1] surface, [2..4] the base's normal (up) in the body's frame, across the
//     material's axis, [5] mu across on edge, [6] edge angle (rad) where the blend starts, [7] where
//     it ends, [8] catch: sideways slip (m/s) toward the lowered edge, [9] catch: its roll (rad),
//     [10] mu across while caught.
int sim_set_contact_edge(void);
// SIM_EDGE_COUNT doubles (in snapshots once an edge is set).
#define SIM_EDGE_CATCH_TIME 0 /* the first step an edge caught, s; -1 before */
#define SIM_EDGE_CATCH_SIDE 1 /* which edge caught: +1 the one on cross(axis, up) (a board along +X
                                 with up +Y: +Z, the toe edge), -1 the other */
#define SIM_EDGE_ANGLE 2      /* this step's edge angle at the first edged contact, rad, + when the
                                 +1 edge is the lower; 0 with none */
#define SIM_EDGE_SLIP 3       /* the sideways slip speed there, m/s, + toward the +1 edge */
#define SIM_EDGE_DUG 4        /* 1 while a caught edge is dug in: until the board rolls back off it
                                 (under half the catch roll) or slides away from it */
#define SIM_EDGE_COUNT 6
double* sim_edge_ptr(void);
// io: [0] surface y, [1] density, [2] linear drag scale, [3] angular decay rate while submerged (1/s),
//     [4] axis-from body a, [5] axis-from body b, [6] axis-to body, [7] upper-body count k,
//     [8..8+k) body indices of the upper body.
int sim_set_water(void);
// Air: quadratic drag on every body at its centre of mass, from its drag coefficients (the ones
// water uses) and its shape's areas: across the long axis 2r x length, along it pi r^2. A posture's
// C_dA is the sum over segments. io: [0] density (kg/m^3), [1..3] wind velocity (m/s).
int sim_set_air(void);
// io: [0] ankle-pitch dof left, [1] ankle-pitch dof right, [2] kp (rad per m of CoM error),
//     [3] kd (rad per m/s), [4] max offset (rad), [5] heading body, [6] support body left,
//     [7] support body right, [8] 1: "forward" is the heading body's +Z as it stands (a board's
//     toe direction, so the centre of mass is held over the board in the board's plane, as the
//     paper's rider on a board does), 0: flattened onto the ground.
int sim_set_balance_config(void);
// A touchdown sensor, computed inside the step: after at least `min air` seconds with nothing of
// the character touching the surroundings, the first step in which a landing body touches records
// the time, the air time before it, and the angle between the body axis (from the midpoint of two
// bodies to a third) and the contact normal under the landing bodies; then, for `window` seconds,
// whether any other body touched (a hand, the back: not a clean landing), and the landing impact.
// io: [0] axis-from a, [1] axis-from b, [2] axis-to, [3] min air (s), [4] window (s),
//     [5] landing body count k, [6..6+k) landing bodies.
int sim_set_touchdown_sensor(void);
// SIM_SENSOR_COUNT doubles, updated every step (part of snapshots when the sensor is set).
#define SIM_SENSOR_TOUCHDOWN_TIME 0 /* -1 before */
#define SIM_SENSOR_AIRTIME 1        /* seconds without contact before it */
#define SIM_SENSOR_AXIS_ERROR 2     /* rad between the body axis and the contact normal */
#define SIM_SENSOR_OTHER_CONTACT 3  /* 1 when a non-landing body touched within the window */
#define SIM_SENSOR_WINDOW_CLOSED 4  /* 1 once the window after touchdown has passed */
#define SIM_SENSOR_IMPACT 5         /* peak force of the surroundings on the character from touchdown
                                       through the window (its momentum's rate less gravity, low-passed
                                       with a 20 ms time constant as a force plate would), in body weights */
#define SIM_SENSOR_COUNT 8
double* sim_sensor_ptr(void);

// The stabilizer, one of two kinds; its on/off flag is in snapshots.
// Off until sim_enable_stabilizer(1), or from every reset when the scene says so.
// SIM_STABILIZER_UPRIGHT: an external PD torque that tips one body's up axis (local +Y) toward world
//   up, damping only its tilt rates (never its yaw), bounded in magnitude (a test rig's hold).
// SIM_STABILIZER_LEAN: the paper's stabilizing force (section 4.2) for a rider on a board. The lean
//   is the angle between the up vector (from the midpoint of the two ankles to the centre of mass)
//   and the vertical plane through both ankles; a PD force on it pushes one body (the pelvis) back
//   toward that plane. It acts only in a step in which the board touches the surroundings, only at
//   right angles to the board's long axis (never along it), and never beyond its bound, so a rider
//   far off balance still falls.
// io: [0] kind, [1] body acted on, [2] kp (upright: N*m/rad; lean: N/rad), [3] kd (N*m*s/rad;
//     N*s/rad), [4] bound (N*m; N), [5] 1: on from every reset; lean only: [6] left ankle's body,
//     [7] right ankle's body (each one's joint to its parent is the ankle), [8] the board,
//     [9..11] the board's long axis in its frame (unit), [12] 1: the plane is vertical in the
//     apparent gravity (gravity less the centre of mass's low-passed acceleration: what a rider in
//     a carve or on a pipe's wall stands against), 0: in world up, as the paper has it;
//     [13] 1: the lean it holds follows the balance controller's target (the rider is held leaning
//     toward the toes or heels by as much as the target asks, so the ankles can edge the board),
//     0: upright (the paper's).
#define SIM_STABILIZER_UPRIGHT 0
#define SIM_STABILIZER_LEAN 1
int sim_set_stabilizer(void);
int sim_enable_stabilizer(int on);
// SIM_STABILIZER_COUNT doubles, this step's stabilizer (recomputed every step, not in snapshots).
#define SIM_STABILIZER_FORCE 0     /* [0..2] the force (N) or torque (N*m) applied, world frame */
#define SIM_STABILIZER_LEAN_ANGLE 3 /* the lean (rad), + toward the normal cross(right - left ankle, up) */
#define SIM_STABILIZER_ACTIVE 4    /* 1 in a step it acted (on, and for the lean kind the board touching) */
#define SIM_STABILIZER_COUNT 6
double* sim_stabilizer_ptr(void);

// The probe: what the page's physics overlays draw, read after a step and never read by it, so a
// run probed or not reaches the same states, bit for bit. Off by default; on, each contact of the
// character with the surroundings carries ODE's joint feedback (its force), the first
// SIM_PROBE_MAX_CONTACTS of a step in the step's contact order. Not in snapshots.
int sim_set_probe(int on);
// Fills sim_probe_ptr() from the last step: its contacts and the balance controller's target.
void sim_write_probe(void);
double* sim_probe_ptr(void);
#define SIM_PROBE_MAX_CONTACTS 48
#define SIM_PROBE_CONTACTS 0    /* contacts recorded in the last step (0 while the probe is off) */
#define SIM_PROBE_BALANCE_ON 1  /* 1 while the balance controller acts */
#define SIM_PROBE_COM 2         /* [2..4] the centre of mass */
#define SIM_PROBE_SUPPORT 5     /* [5..7] the midpoint of the balance's two support bodies */
#define SIM_PROBE_TARGET 8      /* [8..10] the point the controller holds the centre of mass over: the
                                   support moved by its forward target along the heading */
#define SIM_PROBE_HEADER 12
#define SIM_PROBE_CONTACT_DOUBLES 7 /* contact k at SIM_PROBE_HEADER + 7k: body index, position x y z,
                                       force of the surroundings on the body x y z (N, world) */
#define SIM_PROBE_COUNT (SIM_PROBE_HEADER + SIM_PROBE_MAX_CONTACTS * SIM_PROBE_CONTACT_DOUBLES)

// The step's profile (airtime bench): wall time per part of the step, summed by phase, while on.
// Off by default, so a step reads no clock. With `splitSolver`, each step's solve is run first
// with one iteration on the same inputs and the bodies put back exactly, parting the solver's time
// into building the rows (and one iteration) and the further iterations; the states reached are
// the unprofiled run's, bit for bit, either way. Not in snapshots; reset by sim_set_profile.
int sim_set_profile(int on, int splitSolver);
double* sim_profile_ptr(void);

// Heap allocations (malloc, operator new, realloc) the module has made since it started: the
// link wraps malloc and realloc to count them. A step must make none once the scene's buffers have
// grown to the run's needs (tests/allocations.test.ts); the bench reports them per step.
double sim_allocation_count(void);
#define SIM_PROFILE_PHASES 3 /* 0: touching the surroundings; 1: in the air; 2: in water (touching nothing, after its first touch) */
#define SIM_PROFILE_PARTS 8  /* per phase, at SIM_PROFILE_PARTS * phase: */
#define SIM_PROFILE_STEPS 0       /* steps taken in the phase */
#define SIM_PROFILE_SERVOS 1      /* us: the joints' PD torques and limits */
#define SIM_PROFILE_MEDIA 2       /* us: water and air forces */
#define SIM_PROFILE_CONTROLLERS 3 /* us: stabilizer, grips, the apparent vertical */
#define SIM_PROFILE_COLLISION 4   /* us: broad and narrow phase and the contact joints */
#define SIM_PROFILE_ROWS 5        /* us: the solve with one iteration (rows built, island set up); 0 without the split */
#define SIM_PROFILE_ITERATIONS 6  /* us: the rest of the solve (all of it without the split) */
#define SIM_PROFILE_AFTER 7       /* us: after the solve: metrics, sensors, the blow-up check */
#define SIM_PROFILE_COUNT (SIM_PROFILE_PHASES * SIM_PROFILE_PARTS)

// The run's end, decided inside the step: the step the rule is met on is the last one taken.
// io: [0] rule: 0 none (the caller's duration), 1 the upper body all under water (the water
//     sensor), 2 the touchdown sensor's window closed; [1] delay after it (s).
#define SIM_RUN_END_NONE 0
#define SIM_RUN_END_SUBMERGED 1
#define SIM_RUN_END_LANDED 2
int sim_set_run_end(void);

// Continuous control channels: values an input device sets between steps (a stick's axis, in
// [-1, 1] by convention), each driving, through gains declared in data, offsets added to dof
// targets or to the balance target. The take records the values with their step, so a replay sets
// them at the same step; they are in snapshots once a drive is declared. Without drives, nothing
// in the step changes (the shipped scenes, which declare none, keep their state hashes).
#define SIM_CHANNEL_DRIVE_DOF 0              /* adds gain * value (rad) to a dof's target */
#define SIM_CHANNEL_DRIVE_BALANCE_FORWARD 1  /* adds gain * value (m) to the balance target, forward */
// io: [0] channel, [1] drive kind, [2] dof (SIM_CHANNEL_DRIVE_DOF only), [3] gain for values
//     above 0, [4] gain for values below 0 (a crouch bends the knee one way only).
int sim_add_channel_drive(void);
// io: [0..SIM_MAX_CHANNELS) value per channel (NaN keeps it). Takes effect at the next step.
int sim_set_channels(void);
double* sim_channel_ptr(void); // SIM_MAX_CHANNELS current values (read-only view)

// Makes segments that no joint connects collide with each other.
// io: [0] friction mu, [1] soft ERP, [2] soft CFM.
int sim_set_self_collision(void);
// A grip: a ball joint between a point of body a and a point of body b, engaged while an action
// holds the grip (sim_set_grips) once the points are within reach, released when let go.
// io: [0] body a, [1..3] point in a's frame (from its centre of mass), [4] body b, [5..7] point,
//     [8] reach (m). Returns the grip's index, or -1.
int sim_add_grip(void);
// Allocates every per-step buffer. Returns 0, or -1 with sim_last_error set.
int sim_finalize(void);

// --- Running. ---

// io: [0] root x, [1] root y offset, [2] root z, [3] yaw (rad about +Y), [4] pitch (rad about the
// character's left, +X before the yaw: + leans it forward, as a rider stands square to a slope).
// Puts the character in its zero pose at that placement, at rest, controller state cleared, time 0.
int sim_reset(void);
// io: [0] duration (s), [1..1+n) target angle per dof (NaN keeps that dof's current target).
// Each changed dof interpolates linearly from its current target value to the new one.
int sim_set_targets(void);
// io: [0] enabled (0/1), [1] CoM target forward of the support centre (m), [2] lateral (m).
int sim_set_balance(void);
// io: [0..n) per-dof gain scale (multiplies kp and kd; NaN keeps the current scale).
int sim_set_gain_scale(void);
// io: [0..grip count) per grip 1 hold, 0 let go, NaN keep.
int sim_set_grips(void);
int sim_grip_count(void);
int sim_grip_engaged(int grip); // 1 while the grip's joint holds
int sim_step(int steps);
int sim_status(void);
double sim_time(void);
int sim_step_count(void);
int sim_body_count(void);
int sim_dof_count(void);

float* sim_frame_ptr(void);      // SIM_FRAME_FLOATS_PER_BODY * body count; filled by sim_write_frame
void sim_write_frame(void);
double* sim_state_ptr(void);     // SIM_STATE_DOUBLES_PER_BODY * body count; filled by sim_write_state
void sim_write_state(void);
int* sim_touch_ptr(void);        // per body 1 if touching a static this step; filled by sim_write_state
int sim_touching_count(void);    // bodies that touched a static in the last step (no copy)
int sim_touching_mask(void);     // the same bodies as bits (body i: bit i; SIM_MAX_BODIES <= 31)
double* sim_dof_angle_ptr(void); // current joint angle per dof; filled by sim_write_dof_angles
void sim_write_dof_angles(void);
double* sim_dof_target_ptr(void);// current interpolated target per dof; filled by sim_write_dof_angles
double* sim_metrics_ptr(void);   // SIM_METRIC_COUNT doubles, updated every step
double* sim_blowup_ptr(void);    // 3 doubles: SIM_BLOWUP_* reason, body index, speed or spin

// --- Snapshots: the whole state, bit for bit. ---
int sim_snapshot_size(void);
unsigned char* sim_snapshot_ptr(void);
int sim_snapshot_save(void);     // writes sim_snapshot_size() bytes at sim_snapshot_ptr()
int sim_snapshot_load(void);     // reads them back; 0, or -1 when the bytes are not this scene's
// FNV-1a 64 of the snapshot bytes, as 16 hex digits (in a static buffer).
const char* sim_state_hash(void);

#ifdef __cplusplus
}
#endif
#endif
