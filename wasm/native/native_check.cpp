// Native smoke check of the core: builds a two-body hinge and prints joint-angle conventions.
#include <cmath>
#include <cstdio>

#include "airtime_sim.h"

int main() {
  double* io = sim_io_ptr();
  io[0] = 0.001; io[1] = -9.81; io[2] = 0.2; io[3] = 1e-5; io[4] = 200; io[5] = 0;
  sim_begin();
  for (int i = 0; i < 2; ++i) {
    double b[] = {0, 0.05, 0.3, 0, 1, 0.01, 0.002, 0.01, 0, 1.0 - 0.4 * i, 0, 0, 1, 0.2, -1, 0, 0, 0, 1};
    for (int k = 0; k < 19; ++k) io[k] = b[k];
    sim_add_body();
  }
  double j[] = {SIM_JOINT_HINGE, 0, 1, 0, 0.8, 0, 1, 1, 0, 0, -2, 2, 50, 2, 100};
  for (int k = 0; k < 15; ++k) io[k] = j[k];
  if (sim_add_joint() < 0 || sim_finalize() < 0) { std::printf("error: %s\n", sim_last_error()); return 1; }
  io[0] = 0.5; io[1] = 0.7;
  sim_set_targets();
  sim_step(2000);
  sim_write_dof_angles();
  std::printf("hinge target 0.7 -> angle %.4f, time %.3f, hash %s\n", sim_dof_angle_ptr()[0], sim_time(), sim_state_hash());
  return std::fabs(sim_dof_angle_ptr()[0] - 0.7) < 0.1 ? 0 : 1;
}
