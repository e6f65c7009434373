// The TypeScript face of one simulation module instance: builds a validated scene into the C++
// core and exposes stepping, frames, states, metrics and snapshots. Worker-free, so Node (CLI,
// tests) and the browser worker run the very same code.
import type { SceneBundle } from '../model/bundle';
import type { ResolvedAction } from '../model/palette';
import {
  BLOWUP, CHANNEL_DRIVE, EDGE, FRAME_FLOATS_PER_BODY, SIM_MAX_CHANNELS, JOINT, METRIC, PROBE, PROBE_COUNT, PROFILE, RUN_END, SENSOR, SHAPE, STABILIZER, SIM_ABI_VERSION, STATE_DOUBLES_PER_BODY, STATUS,
  type AirtimeModule,
} from './abi';

export interface EntryMetrics {
  /** Simulated time of the first water contact; undefined before it. */
  firstTouch?: number;
  /** Simulated time the upper body was all under water (the cost window closes). */
  submerged?: number;
  /** Integral of the body axis' angle from head-down vertical over the window, rad*s. */
  cost: number;
  angleAtTouchDeg?: number;
  meanAngleDeg?: number;
}

/** Names to indices in order of first appearance (undefined: no name). */
function indexOf(names: (string | undefined)[]): Map<string, number> {
  const out = new Map<string, number>();
  for (const n of names) if (n !== undefined && !out.has(n)) out.set(n, out.size);
  return out;
}

export interface TouchdownReading {
  time: number;
  airtime: number;
  /** The body axis against the ground's normal under the landing bodies, degrees. */
  axisErrorDeg: number;
  /** Another body touched within the window after touchdown. */
  otherContact: boolean;
  windowClosed: boolean;
  /** Peak force of the surroundings on the character from touchdown on, in body weights. */
  impact: number;
}

/** What the edge model saw (SimCore.edge). */
export interface EdgeReading {
  /** Simulated time of the first caught edge; undefined while none has caught. */
  caughtAt: number | undefined;
  /** Which edge caught: +1 the edge on cross(axis, up) (a board's toe edge), -1 the other. */
  caughtSide: number;
  /** The edge angle this step, degrees, + when the +1 edge is the lower; 0 in the air. */
  angleDeg: number;
  /** The sideways slip speed at the contact, m/s, + toward the +1 edge. */
  slip: number;
  /** A caught edge is dug in this step. */
  dug: boolean;
}

export class SimError extends Error {
  override name = 'SimError';
}

const RAD_TO_DEG = 180 / Math.PI;

/** SimCore.probe(): the last step's contacts with the surroundings and the balance target, as the
 *  core wrote them (a view of its memory: read it before the next step, copy what you keep). */
export interface ProbeReading {
  /** Contacts recorded: PROBE.contactDoubles numbers each in `contacts` (body, x y z, fx fy fz). */
  count: number;
  contacts: Float64Array;
  balanceOn: boolean;
  /** The centre of mass, the support midpoint and the balance target (x y z each, world). */
  com: Float64Array;
  support: Float64Array;
  target: Float64Array;
}

/** SimCore.stabilizer(): the stabilizer in the last step. */
export interface StabilizerReading {
  active: boolean;
  leanDeg: number;
  force: [number, number, number];
}

export class SimCore {
  readonly bodyCount: number;
  readonly dofCount: number;
  readonly dt: number;
  private readonly io: Float64Array;
  private readonly frameView: Float32Array;
  private readonly stateView: Float64Array;
  private readonly touchView: Int32Array;
  private readonly metricsView: Float64Array;
  private readonly blowUpView: Float64Array;
  private readonly sensorView: Float64Array;
  private readonly edgeView: Float64Array;
  private readonly stabilizerView: Float64Array;
  private readonly stabilizerReading: StabilizerReading = { active: false, leanDeg: 0, force: [0, 0, 0] };
  private readonly probeView: Float64Array;
  private readonly probeReading: ProbeReading;
  private readonly hasEdge: boolean;
  private readonly snapshotView: Uint8Array;
  private readonly angleView: Float64Array;
  private readonly targetView: Float64Array;

  constructor(
    private readonly m: AirtimeModule,
    readonly bundle: SceneBundle,
  ) {
    if (m._sim_abi_version() !== SIM_ABI_VERSION)
      throw new SimError(`the simulation module speaks ABI ${m._sim_abi_version()}, this page ${SIM_ABI_VERSION}: rebuild it`);
    this.io = new Float64Array(m.HEAPF64.buffer, m._sim_io_ptr(), 512);
    this.dt = bundle.scene.physics.dt;
    this.build();
    this.bodyCount = m._sim_body_count();
    this.dofCount = m._sim_dof_count();
    // The module's heap is fixed in size, so these views stay valid until the next build.
    const heap = m.HEAPU8.buffer;
    this.frameView = new Float32Array(heap, m._sim_frame_ptr(), this.bodyCount * FRAME_FLOATS_PER_BODY);
    this.stateView = new Float64Array(heap, m._sim_state_ptr(), this.bodyCount * STATE_DOUBLES_PER_BODY);
    this.touchView = new Int32Array(heap, m._sim_touch_ptr(), this.bodyCount);
    this.metricsView = new Float64Array(heap, m._sim_metrics_ptr(), METRIC.count);
    this.blowUpView = new Float64Array(heap, m._sim_blowup_ptr(), 3);
    this.sensorView = new Float64Array(heap, m._sim_sensor_ptr(), SENSOR.count);
    this.edgeView = new Float64Array(heap, m._sim_edge_ptr(), EDGE.count);
    this.stabilizerView = new Float64Array(heap, m._sim_stabilizer_ptr(), STABILIZER.count);
    this.probeView = new Float64Array(heap, m._sim_probe_ptr(), PROBE_COUNT);
    const at = (o: number, n: number) => this.probeView.subarray(o, o + n);
    this.probeReading = {
      count: 0, contacts: this.probeView.subarray(PROBE.header), balanceOn: false,
      com: at(PROBE.com, 3), support: at(PROBE.support, 3), target: at(PROBE.target, 3),
    };
    this.hasEdge = bundle.scene.contactMaterials.some((c) => c.edge);
    this.snapshotView = new Uint8Array(heap, m._sim_snapshot_ptr(), m._sim_snapshot_size());
    this.angleView = new Float64Array(heap, m._sim_dof_angle_ptr(), this.dofCount);
    this.targetView = new Float64Array(heap, m._sim_dof_target_ptr(), this.dofCount);
    this.reset();
  }

  private check(result: number, what: string): number {
    if (result < 0) throw new SimError(`${what}: ${this.lastError()}`);
    return result;
  }

  lastError(): string {
    return this.m.UTF8ToString(this.m._sim_last_error());
  }

  private put(values: ArrayLike<number>, at = 0): void {
    for (let i = 0; i < values.length; i++) this.io[at + i] = values[i];
  }

  private build(): void {
    const { scene, character } = this.bundle;
    const m = this.m;
    const p = scene.physics;
    this.put([p.dt, p.gravity, p.contactErp, p.contactCfm, p.maxSpeed, p.solverIterations, p.jointErp]);
    this.check(m._sim_begin(), 'begin');
    // Material and surface names become the core's row and column indices, in order of appearance.
    const materials = indexOf(character.bodies.map((b) => b.material));
    const surfaces = indexOf(scene.statics.map((s) => s.surface));
    for (const b of character.bodies) {
      const s = b.shape;
      const dims = s.type === 'box' ? s.size : s.type === 'capsule' ? [s.radius, s.length, 0] : [s.radius, 0, 0];
      this.put([SHAPE[s.type], ...dims, b.mass, ...b.inertia, ...b.com, b.collides ? 1 : 0, b.drag.normal, b.drag.axial,
        b.material ? materials.get(b.material)! : -1, ...b.quaternion, b.sidecut ?? 0]);
      this.check(m._sim_add_body(), `body ${b.name}`);
    }
    for (const j of character.joints) {
      const head = [JOINT[j.type], character.bodyIndex(j.parent), character.bodyIndex(j.child), ...j.anchor, j.dofs.length];
      const dofs = j.dofs.flatMap((d) => [...d.axis, d.range[0], d.range[1], d.kp, d.kd]);
      this.put([...head, ...dofs, j.torqueLimit]);
      this.check(m._sim_add_joint(), `joint ${j.name}`);
    }
    for (const s of scene.statics) {
      const surface = s.surface ? surfaces.get(s.surface)! : -1;
      if (s.shape === 'box') this.put([SHAPE.box, ...s.size, 0, ...s.center, s.friction, surface]);
      else if (s.shape === 'plane') this.put([SHAPE.plane, ...s.normal, s.offset, 0, 0, 0, s.friction, surface]);
      else if (s.shape === 'mesh') {
        // Vertices then indices, as sim_add_static reads a mesh from the build buffer.
        const build = new Float64Array(m.HEAPF64.buffer, m._sim_build_ptr(), s.vertices.length + s.triangles.length);
        build.set(s.vertices);
        build.set(s.triangles, s.vertices.length);
        this.put([SHAPE.mesh, s.vertices.length / 3, s.triangles.length / 3, 0, 0, ...s.center, s.friction, surface]);
      } else {
        const g = s.grid;
        new Float64Array(m.HEAPF64.buffer, m._sim_build_ptr(), g.heights.length).set(g.heights);
        this.put([SHAPE.heightfield, g.width, g.depth, g.columns, g.rows, ...s.center, s.friction, surface, g.thickness]);
      }
      this.check(m._sim_add_static(), `static ${s.name}`);
    }
    for (const c of scene.contactMaterials) {
      this.put([materials.get(c.material)!, surfaces.get(c.surface)!, c.along, c.across, ...c.axis, c.softErp, c.softCfm]);
      this.check(m._sim_add_contact_material(), `contact material ${c.material} on ${c.surface}`);
      const e = c.edge;
      if (e) {
        this.put([materials.get(c.material)!, surfaces.get(c.surface)!, ...e.up, e.hold, e.blendFrom, e.blendTo, e.catchSlip, e.catchAngle, e.catchMu]);
        this.check(m._sim_set_contact_edge(), `contact edge ${c.material} on ${c.surface}`);
      }
    }
    if (scene.water) {
      const w = scene.water;
      const upper = w.upperBody.map((n) => character.bodyIndex(n));
      this.put([w.surfaceY, w.density, w.dragScale, w.angularDamping, character.bodyIndex(w.axisFrom[0]),
        character.bodyIndex(w.axisFrom[1]), character.bodyIndex(w.axisTo), upper.length, ...upper]);
      this.check(m._sim_set_water(), 'water');
    }
    if (scene.touchdown) {
      const t = scene.touchdown;
      const landing = t.landing.map((n) => character.bodyIndex(n));
      this.put([character.bodyIndex(t.axisFrom[0]), character.bodyIndex(t.axisFrom[1]), character.bodyIndex(t.axisTo), t.minAir, t.window, landing.length, ...landing]);
      this.check(m._sim_set_touchdown_sensor(), 'touchdown sensor');
    }
    if (scene.air) {
      this.put([scene.air.density, ...scene.air.wind]);
      this.check(m._sim_set_air(), 'air');
    }
    if (character.balance) {
      const b = character.balance;
      this.put([character.dofIndex(b.ankles[0]), character.dofIndex(b.ankles[1]), b.kp, b.kd, b.maxOffset,
        character.bodyIndex(b.heading), character.bodyIndex(b.support[0]), character.bodyIndex(b.support[1]), b.plane === 'heading' ? 1 : 0]);
      this.check(m._sim_set_balance_config(), 'balance');
    }
    if (scene.stabilizer) {
      const s = scene.stabilizer;
      const b = (n: string) => character.bodyIndex(n);
      this.put(s.kind === 'upright'
        ? [STABILIZER.upright, b(s.body), s.kp, s.kd, s.maxTorque, s.on ? 1 : 0]
        : [STABILIZER.lean, b(s.body), s.kp, s.kd, s.maxForce, s.on ? 1 : 0, b(s.ankles[0]), b(s.ankles[1]), b(s.board), ...s.axis, s.vertical === 'apparent' ? 1 : 0, s.target === 'balance' ? 1 : 0]);
      this.check(m._sim_set_stabilizer(), 'stabilizer');
    }
    if (character.selfCollision) {
      const c = character.selfCollision;
      this.put([c.friction, c.softErp, c.softCfm]);
      this.check(m._sim_set_self_collision(), 'self-collision');
    }
    for (const g of character.grips) {
      this.put([character.bodyIndex(g.a.body), ...g.a.point, character.bodyIndex(g.b.body), ...g.b.point, g.reach]);
      this.check(m._sim_add_grip(), `grip ${g.name}`);
    }
    // Continuous channels: the palette's channel i is the core's channel i. The core takes a
    // drive's gain per unit of value on each side of 0: plus at +1, and -minus at -1.
    this.bundle.palette.channels.forEach((ch, i) => {
      for (const d of ch.drives) {
        const deg = 'dof' in d ? Math.PI / 180 : 1;
        this.put(['dof' in d ? CHANNEL_DRIVE.dof : CHANNEL_DRIVE.balanceForward, 'dof' in d ? character.dofIndex(d.dof) : -1, d.plus * deg, -d.minus * deg], 1);
        this.io[0] = i;
        this.check(m._sim_add_channel_drive(), `channel ${ch.id}`);
      }
    });
    if (scene.runEnd) {
      this.put([RUN_END[scene.runEnd.after], scene.runEnd.delay]);
      this.check(m._sim_set_run_end(), 'run end');
    }
    this.check(m._sim_finalize(), 'finalize');
  }

  /** Back to time 0: the zero pose at a scene placement, at rest. */
  reset(placement = this.bundle.scene.defaultPlacement, along = 0): void {
    const pl = this.bundle.scene.placements[placement];
    if (!pl) throw new SimError(`scene ${this.bundle.scene.id} has no placement "${placement}"`);
    const run = pl.run ?? [0, 0, 0];
    this.put(along === 0 ? pl.position : pl.position.map((p, k) => p + run[k] * along));
    this.put([pl.yaw, pl.pitch], 3);
    this.check(this.m._sim_reset(), 'reset');
  }

  /** Tells the controllers about an action, effective from the current step. */
  apply(action: ResolvedAction): void {
    if (action.placement && this.stepCount === 0) this.reset(action.placement, action.startOffset ?? 0);
    this.io[0] = action.duration;
    this.put(action.targets, 1);
    this.check(this.m._sim_set_targets(), 'set targets');
    if (action.balance) {
      this.put([action.balance.enabled ? 1 : 0, action.balance.forward, action.balance.lateral]);
      this.check(this.m._sim_set_balance(), 'set balance');
    }
    if (action.gainScale) {
      this.put(action.gainScale);
      this.check(this.m._sim_set_gain_scale(), 'set gain scale');
    }
    if (action.grips) {
      this.put(action.grips);
      this.check(this.m._sim_set_grips(), 'set grips');
    }
    if (action.stabilizer !== undefined) this.setStabilizer(action.stabilizer);
  }

  /** Sets continuous channel values by the palette's channel order (NaN keeps one), from the
   *  next step on. Values outside [-1, 1] are the caller's to avoid; the core only needs them finite. */
  setChannels(values: ArrayLike<number>): void {
    for (let i = 0; i < SIM_MAX_CHANNELS; i++) this.io[i] = i < values.length ? values[i] : NaN;
    this.check(this.m._sim_set_channels(), 'set channels');
  }

  /** Whether grip i's joint holds (the grip was held and its points came within reach). */
  gripEngaged(i: number): boolean {
    return this.m._sim_grip_engaged(i) === 1;
  }

  /** Steps n fixed steps; returns the status (STATUS.blownUp stops all further stepping). */
  step(n: number): number {
    return this.m._sim_step(n);
  }

  get status(): number {
    return this.m._sim_status();
  }
  /** The scene's run-end rule was met: the core takes no further step. */
  get runEnded(): boolean {
    return this.status === STATUS.runEnded;
  }
  get blownUp(): boolean {
    return this.status === STATUS.blownUp;
  }
  /** Why stepping stopped, in words that name the body: null while the run is sound. */
  blowUpMessage(): string | null {
    if (!this.blownUp) return null;
    const [reason, body, value] = this.blowUpView;
    const name = this.bundle.character.bodies[body]?.name ?? `body ${body}`;
    const what = reason === BLOWUP.notFinite ? `${name}'s state stopped being a finite number (NaN)`
      : reason === BLOWUP.speed ? `${name} moved at ${value.toFixed(1)} m/s, past the scene's limit of ${this.bundle.scene.physics.maxSpeed} m/s`
      : `${name} spun at ${value.toFixed(0)} rad/s, past the limit of 1000 rad/s`;
    return `the simulation blew up at t = ${this.time.toFixed(3)} s: ${what}; stepping stopped`;
  }

  get time(): number {
    return this.m._sim_time();
  }
  get stepCount(): number {
    return this.m._sim_step_count();
  }

  /** Copies the render frame (7 floats per body) into out, from index `at` (no allocation). */
  readFrame(out: Float32Array, at = 0): void {
    this.m._sim_write_frame();
    out.set(this.frameView, at);
  }

  /** Copies the full body state (13 doubles per body) into out and the touch flags into touching. */
  readState(out: Float64Array, touching?: Int32Array): void {
    this.m._sim_write_state();
    out.set(this.stateView);
    touching?.set(this.touchView);
  }

  /** Bodies that touched the surroundings in the last step. */
  /** Turns the scene's stabilizer on or off from the current step (kept in snapshots). */
  setStabilizer(on: boolean): void {
    this.check(this.m._sim_enable_stabilizer(on ? 1 : 0), 'stabilizer');
  }

  /** The touchdown sensor (scene.touchdown): undefined before the landing. */
  touchdown(): TouchdownReading | undefined {
    const v = this.sensorView;
    if (!this.bundle.scene.touchdown || v[SENSOR.touchdownTime] < 0) return undefined;
    return {
      time: v[SENSOR.touchdownTime],
      airtime: v[SENSOR.airtime],
      axisErrorDeg: v[SENSOR.axisError] * RAD_TO_DEG,
      otherContact: v[SENSOR.otherContact] === 1,
      windowClosed: v[SENSOR.windowClosed] === 1,
      impact: v[SENSOR.impact],
    };
  }

  /** The edge model (a contact material's `edge`): the first caught edge, and this step's edge angle
   *  and sideways slip; undefined when the scene has no edge model. Side +1 is the edge on
   *  cross(axis, up): a board along +X with up +Y, the toe edge (+Z). */
  edge(): EdgeReading | undefined {
    if (!this.hasEdge) return undefined;
    const v = this.edgeView;
    return {
      caughtAt: v[EDGE.catchTime] >= 0 ? v[EDGE.catchTime] : undefined,
      caughtSide: v[EDGE.catchSide],
      angleDeg: v[EDGE.angle] * RAD_TO_DEG,
      slip: v[EDGE.slip],
      dug: v[EDGE.dug] === 1,
    };
  }

  /** The stabilizer in the last step: whether it acted, the lean it measured (the lean kind) or
   *  the tilt (the upright kind), and the force (N) or torque (N·m) it applied. One object, reused:
   *  copy what you keep. */
  stabilizer(): StabilizerReading {
    const v = this.stabilizerView, r = this.stabilizerReading;
    r.active = v[STABILIZER.active] === 1;
    r.leanDeg = v[STABILIZER.leanAngle] * RAD_TO_DEG;
    r.force[0] = v[STABILIZER.force];
    r.force[1] = v[STABILIZER.force + 1];
    r.force[2] = v[STABILIZER.force + 2];
    return r;
  }

  /** Turns the probe on or off: on, each step records its contacts' points and forces (the
   *  overlays'); the states reached are the same either way. */
  setProbe(on: boolean): void {
    this.check(this.m._sim_set_probe(on ? 1 : 0), 'probe');
  }

  /** Profiles the steps from now on (airtime bench): wall time per part, summed by phase; with
   *  `splitSolver` the solve is parted into building rows and iterating. Off: no clock is read. */
  setProfile(on: boolean, splitSolver = false): void {
    this.m._sim_set_profile(on ? 1 : 0, splitSolver ? 1 : 0);
  }

  /** The profile so far: per phase (PROFILE.phases), steps and µs per part (PROFILE's indices). */
  profile(): number[][] {
    const v = new Float64Array(this.m.HEAPF64.buffer, this.m._sim_profile_ptr(), PROFILE.phases.length * PROFILE.parts);
    return PROFILE.phases.map((_, i) => Array.from(v.subarray(i * PROFILE.parts, (i + 1) * PROFILE.parts)));
  }

  /** Heap allocations the module has made since it was loaded (malloc and realloc, counted by the
   *  link's wrap): what a run of steps allocates is the difference across it. */
  allocationCount(): number {
    return this.m._sim_allocation_count();
  }

  /** The last step's contacts (with the probe on) and the balance target. One object, reused. */
  probe(): ProbeReading {
    this.m._sim_write_probe();
    const r = this.probeReading, v = this.probeView;
    r.count = v[PROBE.contacts];
    r.balanceOn = v[PROBE.balanceOn] === 1;
    return r;
  }

  /** The bodies that touched the surroundings in the last step, body i as bit i. */
  get touchingMask(): number {
    return this.m._sim_touching_mask();
  }

  get touchingCount(): number {
    return this.m._sim_touching_count();
  }

  /** Current joint angle and interpolated target per dof (radians). */
  readDofs(angles: Float64Array, targets?: Float64Array): void {
    this.m._sim_write_dof_angles();
    angles.set(this.angleView);
    targets?.set(this.targetView);
  }

  /** Time the cost window closed (upper body under water), or -1: no allocation, for per-step use. */
  get submergedTime(): number {
    return this.metricsView[METRIC.upperSubmerged];
  }

  /** The entry cost integrated so far (rad*s): no allocation, for per-step use. */
  get entryCost(): number {
    return this.metricsView[METRIC.entryCost];
  }

  entryMetrics(): EntryMetrics {
    const v = this.metricsView;
    const touched = v[METRIC.firstWaterTouch] >= 0;
    const submerged = v[METRIC.upperSubmerged] >= 0;
    return {
      firstTouch: touched ? v[METRIC.firstWaterTouch] : undefined,
      submerged: submerged ? v[METRIC.upperSubmerged] : undefined,
      cost: v[METRIC.entryCost],
      angleAtTouchDeg: touched ? v[METRIC.entryAngleTouch] * RAD_TO_DEG : undefined,
      meanAngleDeg: submerged ? v[METRIC.entryAngleMean] * RAD_TO_DEG : undefined,
    };
  }

  get snapshotSize(): number {
    return this.snapshotView.length;
  }

  /** The whole state as bytes (a copy; into out when given). */
  saveSnapshot(out = new Uint8Array(this.snapshotView.length)): Uint8Array {
    this.check(this.m._sim_snapshot_save(), 'snapshot');
    out.set(this.snapshotView);
    return out;
  }

  loadSnapshot(bytes: Uint8Array): void {
    if (bytes.length !== this.snapshotView.length) throw new SimError(`snapshot is ${bytes.length} bytes, this scene's are ${this.snapshotView.length}`);
    this.snapshotView.set(bytes);
    this.check(this.m._sim_snapshot_load(), 'restore');
  }

  /** 64-bit FNV-1a of the whole state, 16 hex digits. */
  stateHash(): string {
    return this.m.UTF8ToString(this.m._sim_state_hash());
  }
}
