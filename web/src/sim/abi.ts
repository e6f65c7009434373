// Mirrors wasm/include/airtime_sim.h: constants and the module's exported functions.
// tests/abi.test.ts checks these against the built module.

export const SIM_ABI_VERSION = 9;
export const SIM_IO_DOUBLES = 512;
export const SIM_BUILD_DOUBLES = 65536;
export const SIM_MAX_MATERIALS = 8;
export const SIM_MAX_SURFACES = 16;
export const SIM_MAX_CHANNELS = 8;
export const SIM_MAX_CHANNEL_DRIVES = 64;
export const FRAME_FLOATS_PER_BODY = 7; // px py pz qx qy qz qw
export const STATE_DOUBLES_PER_BODY = 13; // px py pz qx qy qz qw vx vy vz wx wy wz

export const SHAPE = { capsule: 0, box: 1, sphere: 2, plane: 3, heightfield: 4, mesh: 5 } as const;
export const JOINT = { ball: 0, hinge: 1, universal: 2, fixed: 3 } as const;
export const STATUS = { ok: 0, blownUp: 1, notReady: 2, runEnded: 4 } as const;
/** What a continuous channel drives (sim_add_channel_drive io[1]). */
export const CHANNEL_DRIVE = { dof: 0, balanceForward: 1 } as const;
export const RUN_END = { none: 0, submerged: 1, landed: 2 } as const;

/** The touchdown sensor's outputs: sim_sensor_ptr()[...]. */
export const SENSOR = { touchdownTime: 0, airtime: 1, axisError: 2, otherContact: 3, windowClosed: 4, impact: 5, count: 8 } as const;

/** The edge model's readings: sim_edge_ptr() (SIM_EDGE_* in airtime_sim.h). */
export const EDGE = { catchTime: 0, catchSide: 1, angle: 2, slip: 3, dug: 4, count: 6 } as const;

/** The stabilizer's kinds and its readings: sim_stabilizer_ptr() (SIM_STABILIZER_* in airtime_sim.h). */
export const STABILIZER = { upright: 0, lean: 1, force: 0, leanAngle: 3, active: 4, count: 6 } as const;

/** Why stepping stopped: sim_blowup_ptr()[0]. */
/** The probe (sim_probe_ptr(), SIM_PROBE_* in airtime_sim.h): the last step's contacts and balance target. */
export const PROBE = { contacts: 0, balanceOn: 1, com: 2, support: 5, target: 8, header: 12, contactDoubles: 7, maxContacts: 48 } as const;
export const PROBE_COUNT = PROBE.header + PROBE.maxContacts * PROBE.contactDoubles;
/** The step's profile (sim_profile_ptr(), SIM_PROFILE_* in airtime_sim.h): per phase, steps then µs per part. */
export const PROFILE = {
  phases: ['touching', 'air', 'water'], parts: 8,
  steps: 0, servos: 1, media: 2, controllers: 3, collision: 4, rows: 5, iterations: 6, after: 7,
} as const;
export const BLOWUP = { none: 0, notFinite: 1, speed: 2, spin: 3 } as const;

export const METRIC = {
  firstWaterTouch: 0,
  upperSubmerged: 1,
  entryCost: 2,
  entryAngleTouch: 3,
  entryAngleMean: 4,
  maxEnergy: 5,
  count: 8,
} as const;

/** The raw Emscripten module: heap views and the C exports of airtime_sim.h. */
export interface AirtimeModule {
  HEAPF64: Float64Array;
  HEAPF32: Float32Array;
  HEAP32: Int32Array;
  HEAPU8: Uint8Array;
  UTF8ToString(ptr: number): string;
  _sim_abi_version(): number;
  _sim_io_ptr(): number;
  _sim_last_error(): number;
  _sim_build_ptr(): number;
  _sim_begin(): number;
  _sim_add_body(): number;
  _sim_add_joint(): number;
  _sim_add_static(): number;
  _sim_add_contact_material(): number;
  _sim_set_contact_edge(): number;
  _sim_edge_ptr(): number;
  _sim_set_water(): number;
  _sim_set_air(): number;
  _sim_set_balance_config(): number;
  _sim_set_self_collision(): number;
  _sim_set_touchdown_sensor(): number;
  _sim_set_stabilizer(): number;
  _sim_set_run_end(): number;
  _sim_enable_stabilizer(on: number): number;
  _sim_stabilizer_ptr(): number;
  _sim_set_probe(on: number): number;
  _sim_set_profile(on: number, splitSolver: number): number;
  _sim_profile_ptr(): number;
  _sim_allocation_count(): number;
  _sim_write_probe(): void;
  _sim_probe_ptr(): number;
  _sim_sensor_ptr(): number;
  _sim_add_grip(): number;
  _sim_add_channel_drive(): number;
  _sim_set_channels(): number;
  _sim_channel_ptr(): number;
  _sim_finalize(): number;
  _sim_reset(): number;
  _sim_set_targets(): number;
  _sim_set_balance(): number;
  _sim_set_gain_scale(): number;
  _sim_set_grips(): number;
  _sim_grip_count(): number;
  _sim_grip_engaged(grip: number): number;
  _sim_step(steps: number): number;
  _sim_status(): number;
  _sim_time(): number;
  _sim_step_count(): number;
  _sim_body_count(): number;
  _sim_dof_count(): number;
  _sim_frame_ptr(): number;
  _sim_write_frame(): void;
  _sim_state_ptr(): number;
  _sim_write_state(): void;
  _sim_touch_ptr(): number;
  _sim_touching_count(): number;
  _sim_touching_mask(): number;
  _sim_dof_angle_ptr(): number;
  _sim_write_dof_angles(): void;
  _sim_dof_target_ptr(): number;
  _sim_metrics_ptr(): number;
  _sim_blowup_ptr(): number;
  _sim_snapshot_size(): number;
  _sim_snapshot_ptr(): number;
  _sim_snapshot_save(): number;
  _sim_snapshot_load(): number;
  _sim_state_hash(): number;
}

export interface ModuleOptions {
  wasmBinary?: ArrayBuffer | Uint8Array;
  locateFile?: (path: string) => string;
  onAbort?: (what: unknown) => void;
  print?: (text: string) => void;
  printErr?: (text: string) => void;
}

export type ModuleFactory = (options: ModuleOptions) => Promise<AirtimeModule>;
