// Replays an ABI call trace (web/src/cli/recordTrace.ts) natively, timing the steps: the native
// build for profiling (perf, callgrind) and for comparing against the wasm module's speed.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "airtime_sim.h"

int main(int argc, char** argv) {
  if (argc < 2) { std::fprintf(stderr, "usage: airtime_replay <trace> [repeats]\n"); return 2; }
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 1;
  double stepSeconds = 0;
  long steps = 0;
  for (int r = 0; r < repeats; ++r) {
    std::ifstream in(argv[1]);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::string name;
      ls >> name;
      if (name == "step") {
        int n; ls >> n;
        auto t0 = std::chrono::steady_clock::now();
        sim_step(n);
        stepSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        steps += n;
        continue;
      }
      int count; ls >> count;
      double* io = sim_io_ptr();
      std::memset(io, 0, SIM_IO_DOUBLES * sizeof(double));
      for (int i = 0; i < count; ++i) { std::string v; ls >> v; io[i] = v == "nan" ? NAN : std::strtod(v.c_str(), nullptr); }
      int rc = 0;
      if (name == "begin") rc = sim_begin();
      else if (name == "add_body") rc = sim_add_body();
      else if (name == "add_joint") rc = sim_add_joint();
      else if (name == "add_static") rc = sim_add_static();
      else if (name == "set_water") rc = sim_set_water();
      else if (name == "set_balance_config") rc = sim_set_balance_config();
      else if (name == "finalize") rc = sim_finalize();
      else if (name == "reset") rc = sim_reset();
      else if (name == "set_targets") rc = sim_set_targets();
      else if (name == "set_balance") rc = sim_set_balance();
      else if (name == "set_gain_scale") rc = sim_set_gain_scale();
      else { std::fprintf(stderr, "unknown call %s\n", name.c_str()); return 1; }
      if (rc < 0) { std::fprintf(stderr, "%s: %s\n", name.c_str(), sim_last_error()); return 1; }
    }
  }
  std::printf("{\"steps\": %ld, \"microsecondsPerStep\": %.2f, \"simTime\": %.3f, \"stateHash\": \"%s\"}\n",
              steps, 1e6 * stepSeconds / steps, sim_time(), sim_state_hash());
  return 0;
}
