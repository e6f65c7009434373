// Replays an ABI call trace (web/src/cli/recordTrace.ts) natively, timing the steps: the native
// build for profiling (perf, callgrind) and for comparing against the wasm module's speed.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "airtime_sim.h"

int main(int argc, char** argv) {
  if (argc < 2) { std::fprintf(stderr, "usage: airtime_replay <trace> [repeats]\n"); return 2; }
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 1;
  double stepSeconds = 0;
  long steps = 0;
  for (int r = 0; r <= repeats; ++r) {
    // The extra last pass is profiled part by part (sim_set_profile), untimed as a whole.
    const bool profiling = r == repeats;
    std::ifstream in(argv[1]);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::string name;
      ls >> name;
      if (name == "step") {
        int n; ls >> n;
        if (profiling) { sim_step(n); continue; }
        const int before = sim_step_count();
        auto t0 = std::chrono::steady_clock::now();
        sim_step(n);
        stepSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        steps += sim_step_count() - before;  // a run that ended takes no more steps
        continue;
      }
      int count; ls >> count;
      auto read = [&](double* out) {
        for (int i = 0; i < count; ++i) { std::string v; ls >> v; out[i] = v == "nan" ? NAN : std::strtod(v.c_str(), nullptr); }
      };
      if (name == "build") {  // a height field's or mesh's bulk data, for the next add_static
        read(sim_build_ptr());
        continue;
      }
      double* io = sim_io_ptr();
      std::memset(io, 0, SIM_IO_DOUBLES * sizeof(double));
      read(io);
      if (name == "enable_stabilizer") { sim_enable_stabilizer(static_cast<int>(io[0])); continue; }
      if (name == "reset" && profiling) sim_set_profile(1, 1);
      static const std::map<std::string, int (*)(void)> kCalls = {
          {"begin", sim_begin}, {"add_body", sim_add_body}, {"set_contact_edge", sim_set_contact_edge}, {"add_joint", sim_add_joint},
          {"add_static", sim_add_static}, {"add_contact_material", sim_add_contact_material},
          {"add_grip", sim_add_grip}, {"add_channel_drive", sim_add_channel_drive},
          {"set_water", sim_set_water}, {"set_air", sim_set_air}, {"set_balance_config", sim_set_balance_config},
          {"set_self_collision", sim_set_self_collision}, {"set_touchdown_sensor", sim_set_touchdown_sensor},
          {"set_stabilizer", sim_set_stabilizer}, {"set_run_end", sim_set_run_end}, {"finalize", sim_finalize},
          {"reset", sim_reset}, {"set_targets", sim_set_targets}, {"set_balance", sim_set_balance},
          {"set_gain_scale", sim_set_gain_scale}, {"set_grips", sim_set_grips}, {"set_channels", sim_set_channels}};
      const auto call = kCalls.find(name);
      if (call == kCalls.end()) { std::fprintf(stderr, "unknown call %s\n", name.c_str()); return 1; }
      const int rc = call->second();
      if (rc < 0) { std::fprintf(stderr, "%s: %s\n", name.c_str(), sim_last_error()); return 1; }
    }
  }
  // The profile as `airtime bench` gives it: per phase with steps, µs per step and per part.
  static const char* const kPhases[] = {"touching", "air", "water"};
  static const char* const kParts[] = {"steps", "servos", "media", "controllers", "collision", "rows", "iterations", "after"};
  std::string profile;
  const double* p = sim_profile_ptr();
  for (int ph = 0; ph < SIM_PROFILE_PHASES; ++ph) {
    const double* q = p + ph * SIM_PROFILE_PARTS;
    if (q[SIM_PROFILE_STEPS] == 0) continue;
    char buf[512];
    double total = 0;
    for (int k = 1; k < SIM_PROFILE_PARTS; ++k) total += q[k] / q[SIM_PROFILE_STEPS];
    int at = std::snprintf(buf, sizeof buf, "%s\"%s\": {\"steps\": %.0f, \"microsecondsPerStep\": %.1f", profile.empty() ? "" : ", ",
                           kPhases[ph], q[SIM_PROFILE_STEPS], total);
    for (int k = 1; k < SIM_PROFILE_PARTS; ++k)
      at += std::snprintf(buf + at, sizeof buf - at, ", \"%s\": %.1f", kParts[k], q[k] / q[SIM_PROFILE_STEPS]);
    std::snprintf(buf + at, sizeof buf - at, "}");
    profile += buf;
  }
  std::printf("{\"steps\": %ld, \"microsecondsPerStep\": %.2f, \"simTime\": %.3f, \"stateHash\": \"%s\", \"profile\": {%s}}\n",
              steps, 1e6 * stepSeconds / steps, sim_time(), sim_state_hash(), profile.c_str());
  return 0;
}
