// What the overlays that need the core's own readings draw, and what the plot panel plots: a
// take's motion run again from the start with the core's probe on (the run is deterministic, so
// it is the take, step for step), sampled every 10 ms. Per sample: the contacts with the
// surroundings (point and force), the balance controller's target against the centre of mass,
// the edge model's edge angle, the stabilizer's force, every dof's angle and target, the
// sport's cost as far as it is known, and the somersault and twist turned since the start.
// Sport-neutral: the sport's cost comes in as a function.
import type { CharacterDef } from '../model/character';
import type { Motion } from '../model/motion';
import { PROBE } from '../sim/abi';
import { durationSteps, runMotion } from '../sim/runMotion';
import type { ProbeReading, SimCore } from '../sim/SimCore';
import { cross, dot, rotate, twistBetween, type V3 } from './geometry';

const EVERY_S = 0.01;
/** Numbers per contact in ProbeTrack.contacts: x y z, then the force on the body fx fy fz (N). */
export const CONTACT_FLOATS = 6;
/** Numbers per sample in ProbeTrack.balance: on (1/0), com xyz, support xyz, target xyz. */
export const BALANCE_FLOATS = 10;
/** Numbers per sample in ProbeTrack.net: the force of the surroundings on the character (N, xyz)
 *  and its centre of pressure (xyz), each the mean over the steps since the last sample. */
export const NET_FLOATS = 6;
/** Numbers per sample in ProbeTrack.stabilizer: active (1/0), force xyz (N). */
export const STABILIZER_FLOATS = 4;

export interface ProbeTrack {
  /** Seconds between samples; sample j is the state after round(j * every / dt) steps. */
  every: number;
  samples: number;
  /** Per sample, contacts recorded (at most maxContacts), and maxContacts * CONTACT_FLOATS numbers. */
  maxContacts: number;
  contactCount: Uint8Array;
  contacts: Float32Array;
  balance: Float32Array;
  /** The whole contact force and where it acts (NET_FLOATS a sample): one step's forces jitter
   *  with the solver, their mean over 10 ms does not. The centre of pressure is NaN without contact. */
  net: Float32Array;
  /** Degrees, + the board's or ski's +1 edge lowered; NaN where the scene has no edge model. */
  edgeDeg: Float32Array;
  stabilizer: Float32Array;
  dofs: number;
  /** Radians, dofs numbers per sample. */
  dofAngles: Float32Array;
  dofTargets: Float32Array;
  /** The sport's cost as far as the run has gone (NaN until there is one). */
  cost: Float32Array;
  /** Degrees turned since the start by the body the plot follows: somersault, + forward (about its
   *  own +x, the character's left), and twist, about its own long axis (+y). */
  somersault: Float32Array;
  twist: Float32Array;
  /** The character's weight (N), to scale force arrows. */
  weight: number;
  /** The run's final state hash: the take's, when the take is this motion. */
  stateHash: string;
}

/** The body whose somersault and twist the plot follows: the heaviest, the trunk of any human model. */
export function trunkOf(character: CharacterDef): number {
  let best = 0;
  character.bodies.forEach((b, i) => {
    if (b.mass > character.bodies[best].mass) best = i;
  });
  return best;
}

/**
 * Runs `motion` from the start on `core` with the probe on. `turnBody` is the body whose
 * somersault and twist are followed (the trunk); `cost` reads the sport's cost from the core.
 */
export function probeTrack(core: SimCore, motion: Motion, turnBody: number, cost?: (core: SimCore) => number | null): ProbeTrack {
  const dt = core.dt;
  const every = Math.max(1, Math.round(EVERY_S / dt));
  const cap = Math.floor(durationSteps(core, motion) / every) + 1;
  const maxContacts = PROBE.maxContacts;
  const nd = core.dofCount;
  const t: ProbeTrack = {
    every: every * dt, samples: 0, maxContacts,
    contactCount: new Uint8Array(cap), contacts: new Float32Array(cap * maxContacts * CONTACT_FLOATS),
    balance: new Float32Array(cap * BALANCE_FLOATS), net: new Float32Array(cap * NET_FLOATS), edgeDeg: new Float32Array(cap), stabilizer: new Float32Array(cap * STABILIZER_FLOATS),
    dofs: nd, dofAngles: new Float32Array(cap * nd), dofTargets: new Float32Array(cap * nd),
    cost: new Float32Array(cap), somersault: new Float32Array(cap), twist: new Float32Array(cap),
    weight: -core.bundle.scene.physics.gravity * core.bundle.character.bodies.reduce((m, b) => m + b.mass, 0),
    stateHash: '',
  };
  const angles = new Float64Array(nd), targets = new Float64Array(nd);
  const state = new Float64Array(core.bodyCount * 13);
  const at = turnBody * 13;
  // The steps since the last sample: summed force, and the force-weighted point (normal part).
  let fx = 0, fy = 0, fz = 0, px = 0, py = 0, pz = 0, pw = 0, stepsIn = 0;
  const accumulate = (p: ProbeReading) => {
    const n = Math.min(p.count, maxContacts);
    for (let k = 0; k < n; k++) {
      const o = k * PROBE.contactDoubles, c = p.contacts;
      fx += c[o + 4];
      fy += c[o + 5];
      fz += c[o + 6];
      const w = Math.hypot(c[o + 4], c[o + 5], c[o + 6]);
      px += w * c[o + 1];
      py += w * c[o + 2];
      pz += w * c[o + 3];
      pw += w;
    }
    stepsIn++;
  };
  let prevAxis: V3 | null = null, prevQ: number[] = [], somersault = 0, twist = 0;
  const sample = (p: ProbeReading) => {
    const j = t.samples;
    if (j >= cap) return;
    t.samples++;
    const n = Math.min(p.count, maxContacts);
    t.contactCount[j] = n;
    for (let k = 0; k < n; k++) {
      const src = k * PROBE.contactDoubles, dst = (j * maxContacts + k) * CONTACT_FLOATS;
      for (let c = 0; c < CONTACT_FLOATS; c++) t.contacts[dst + c] = p.contacts[src + 1 + c];
    }
    const o = j * NET_FLOATS, m = stepsIn > 0 ? 1 / stepsIn : 0;
    t.net[o] = fx * m;
    t.net[o + 1] = fy * m;
    t.net[o + 2] = fz * m;
    t.net[o + 3] = pw > 0 ? px / pw : NaN;
    t.net[o + 4] = pw > 0 ? py / pw : NaN;
    t.net[o + 5] = pw > 0 ? pz / pw : NaN;
    fx = fy = fz = px = py = pz = pw = stepsIn = 0;
    const b = j * BALANCE_FLOATS;
    t.balance[b] = p.balanceOn ? 1 : 0;
    t.balance.set(p.com, b + 1);
    t.balance.set(p.support, b + 4);
    t.balance.set(p.target, b + 7);
    t.edgeDeg[j] = core.edge()?.angleDeg ?? NaN;
    const s = core.stabilizer();
    t.stabilizer[j * STABILIZER_FLOATS] = s.active ? 1 : 0;
    t.stabilizer.set(s.force, j * STABILIZER_FLOATS + 1);
    core.readDofs(angles, targets);
    t.dofAngles.set(angles, j * nd);
    t.dofTargets.set(targets, j * nd);
    t.cost[j] = cost?.(core) ?? NaN;
    // Somersault and twist, summed sample to sample (a turn of under 180° between samples).
    core.readState(state);
    const q = [state[at + 3], state[at + 4], state[at + 5], state[at + 6]];
    const axis = rotate(q, 0, [0, 1, 0]);
    if (prevAxis) {
      const side = rotate(q, 0, [1, 0, 0]);
      somersault += Math.atan2(dot(cross(prevAxis, axis), side), dot(prevAxis, axis));
      twist += twistBetween(prevQ, q, prevAxis, axis);
    }
    prevAxis = axis;
    prevQ = q;
    t.somersault[j] = (somersault * 180) / Math.PI;
    t.twist[j] = (twist * 180) / Math.PI;
  };
  core.reset();
  core.setProbe(true);
  try {
    sample(core.probe());
    const run = runMotion(core, motion, {
      source: 'the take',
      onStep: (c) => {
        const p = c.probe(); // one reading a step, for the 10 ms mean and the sample
        accumulate(p);
        if (c.stepCount % every === 0) sample(p);
      },
    });
    t.stateHash = run.stateHash;
  } finally {
    core.setProbe(false);
  }
  return t;
}

/** The sample at time `time` (s), clamped to the track. */
export function probeSampleAt(track: ProbeTrack, time: number): number {
  return Math.max(0, Math.min(track.samples - 1, Math.round(time / track.every)));
}
