// The C ABI (airtime_sim.h) over one Simulation per module instance.
#include "airtime_sim.h"

#include <cstddef>

#include "simulation.h"

namespace {
airtime::Simulation& sim() {
  static airtime::Simulation instance;
  return instance;
}
}  // namespace

// The allocation counter (sim_allocation_count): the link wraps malloc and realloc (CMakeLists.txt),
// so every allocation, ODE's and the C++ runtime's included, passes here.
namespace {
double allocations = 0;
}
extern "C" {
void* __real_malloc(size_t size);
void* __real_realloc(void* p, size_t size);
void* __wrap_malloc(size_t size) {
  allocations += 1;
  return __real_malloc(size);
}
void* __wrap_realloc(void* p, size_t size) {
  allocations += 1;
  return __real_realloc(p, size);
}
double sim_allocation_count(void) { return allocations; }

int sim_abi_version(void) { return SIM_ABI_VERSION; }
double* sim_io_ptr(void) { return sim().io; }
const char* sim_last_error(void) { return sim().lastError.c_str(); }
double* sim_build_ptr(void) { return sim().buildData(); }

int sim_begin(void) { return sim().begin(); }
int sim_add_body(void) { return sim().addBody(); }
int sim_add_joint(void) { return sim().addJoint(); }
int sim_add_static(void) { return sim().addStatic(); }
int sim_add_contact_material(void) { return sim().addContactMaterial(); }
int sim_set_contact_edge(void) { return sim().setContactEdge(); }
double* sim_edge_ptr(void) { return sim().edge(); }
int sim_set_water(void) { return sim().setWater(); }
int sim_set_air(void) { return sim().setAir(); }
int sim_set_balance_config(void) { return sim().setBalanceConfig(); }
int sim_set_self_collision(void) { return sim().setSelfCollision(); }
int sim_set_touchdown_sensor(void) { return sim().setTouchdownSensor(); }
int sim_set_stabilizer(void) { return sim().setStabilizer(); }
int sim_set_run_end(void) { return sim().setRunEnd(); }
int sim_enable_stabilizer(int on) { return sim().enableStabilizer(on); }
double* sim_stabilizer_ptr(void) { return sim().stabilizerOut(); }
int sim_set_probe(int on) { return sim().setProbe(on); }
void sim_write_probe(void) { sim().writeProbe(); }
double* sim_probe_ptr(void) { return sim().probe(); }
int sim_set_profile(int on, int split) { return sim().setProfile(on, split); }
double* sim_profile_ptr(void) { return sim().profile(); }
double* sim_sensor_ptr(void) { return sim().sensors(); }
int sim_add_grip(void) { return sim().addGrip(); }
int sim_add_channel_drive(void) { return sim().addChannelDrive(); }
int sim_set_channels(void) { return sim().setChannels(); }
double* sim_channel_ptr(void) { return sim().channels(); }
int sim_finalize(void) { return sim().finalize(); }

int sim_reset(void) { return sim().reset(); }
int sim_set_targets(void) { return sim().setTargets(); }
int sim_set_balance(void) { return sim().setBalance(); }
int sim_set_gain_scale(void) { return sim().setGainScale(); }
int sim_set_grips(void) { return sim().setGrips(); }
int sim_grip_count(void) { return sim().gripCount(); }
int sim_grip_engaged(int grip) { return sim().gripEngaged(grip); }
int sim_step(int steps) { return sim().step(steps); }
int sim_status(void) { return sim().status(); }
double sim_time(void) { return sim().time(); }
int sim_step_count(void) { return sim().stepCount(); }
int sim_body_count(void) { return sim().bodyCount(); }
int sim_dof_count(void) { return sim().dofCount(); }

float* sim_frame_ptr(void) { return sim().frame(); }
void sim_write_frame(void) { sim().writeFrame(); }
double* sim_state_ptr(void) { return sim().state(); }
void sim_write_state(void) { sim().writeState(); }
int* sim_touch_ptr(void) { return sim().touch(); }
int sim_touching_count(void) { return sim().touchingCount(); }
int sim_touching_mask(void) { return sim().touchingMask(); }
double* sim_dof_angle_ptr(void) { return sim().dofAngles(); }
void sim_write_dof_angles(void) { sim().writeDofAngles(); }
double* sim_dof_target_ptr(void) { return sim().dofTargets(); }
double* sim_metrics_ptr(void) { return sim().metrics(); }
double* sim_blowup_ptr(void) { return sim().blowUpInfo(); }

int sim_snapshot_size(void) { return sim().snapshotSize(); }
unsigned char* sim_snapshot_ptr(void) { return sim().snapshotPtr(); }
int sim_snapshot_save(void) { return sim().saveSnapshot(); }
int sim_snapshot_load(void) { return sim().loadSnapshot(); }
const char* sim_state_hash(void) { return sim().stateHash(); }
}
