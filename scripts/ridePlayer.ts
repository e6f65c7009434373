// A scripted player for the gamepad terrains (scenes ride-*): it drives the sticks every frame
// (8 steps, 60 Hz) from what it sees of the rider, as a person would, and presses the buttons.
// It steers toward the next gate's middle (else the run's centre line), springs an ollie where
// the run reaches given distances, and can spin (the twist stick) and grab (a button) in the air.
// Used by scripts/recordRide.ts to record the shipped ride presets; not part of the app.
import { controlTrackOf, type Motion, type MotionEvent } from '../web/src/model/motion';
import type { SimCore } from '../web/src/sim/SimCore';
import { Take } from '../web/src/sim/Take';

export interface Trick {
  /** Where the ollie starts: the pelvis's distance down the run (z, m). */
  at: number;
  /** The twist stick from the pop until the landing crouch; `wind` of it the other way while crouching. */
  spin?: number;
  wind?: number;
  /** A button pressed `grabAt` s after the ollie starts (its y: how fast), let go with a crouch press at `grabOff` s. */
  grab?: string;
  grabAt?: number;
  grabOff?: number;
  grabY?: number;
  /** This ollie's own spring, landing crouch and air bend (else the player's: PlayerOptions). */
  ext?: number;
  extT?: number;
  land?: number;
  landT?: number;
  airBend?: number;
}

export interface PlayerOptions {
  seconds: number;
  /** Replay this earlier run up to `fromT` s, then take over (the page's "ride again from here"). */
  from?: Motion;
  fromT?: number;
  tricks?: Trick[];
  /** The ollie: crouch stick while springing (-1: tall), for how long (s), the landing crouch, until
   *  `landT` s after the ollie starts, and the waist bend in the air. */
  ext?: number;
  extT?: number;
  land?: number;
  landT?: number;
  airBend?: number;
  /** Steering: gain on the heading error, look-ahead (m), the toe stick's dead band, the heel's scale. */
  gain?: number;
  look?: number;
  toe0?: number;
  heel?: number;
}

const FRAME = 8;

/** Rides `core`'s scene with the scripted player; returns the take (its events and controls are the run). */
export function ride(core: SimCore, o: PlayerOptions): Take {
  const take = new Take(core, Math.round(o.seconds / core.dt));
  let fromStep = 0;
  if (o.from) {
    take.player.setControls(controlTrackOf('from', o.from, core.bundle.palette));
    take.rewind(o.from.events, true);
    fromStep = Math.round((o.fromT ?? 0) / core.dt / FRAME) * FRAME;
    take.advance(fromStep);
    take.cutAt(fromStep);
  } else take.rewind([{ t: 0, action: 'crouch', x: 0.5, y: 0.5 }] as MotionEvent[], true);
  const player = new RidePlayer(core, o);
  if (fromStep > 0) player.takeOver();
  for (let k = fromStep; k < take.durationSteps && !take.finished; k += FRAME) player.frame(take, k);
  return take;
}

/** What the player remembers between frames (a search saves it to try many endings from one point). */
export interface PlayerMemory {
  started: number[];
  grabbed: number[];
  switchStance: boolean;
}

/** The player: one `frame` per 8 steps, reading the rider and driving `take` at its live edge. */
export class RidePlayer {
  private readonly state: Float64Array;
  private readonly sticks: Float64Array;
  private readonly P: number;
  private readonly BOARD: number;
  private readonly LEAN: number;
  private readonly CROUCH: number;
  private readonly BEND: number;
  private readonly TWIST: number;
  private memory: PlayerMemory;

  constructor(private readonly core: SimCore, public options: PlayerOptions) {
    const bundle = core.bundle;
    this.P = bundle.character.bodyIndex('pelvis');
    this.BOARD = bundle.character.bodyIndex('board');
    this.state = new Float64Array(core.bodyCount * 13);
    this.sticks = new Float64Array(bundle.palette.channels.length);
    const channel = (id: string) => bundle.palette.channels.findIndex((c) => c.id === id);
    [this.LEAN, this.CROUCH, this.BEND, this.TWIST] = ['lean', 'crouch-height', 'bend', 'twist'].map(channel);
    this.memory = { started: [], grabbed: [], switchStance: false };
  }

  save(): PlayerMemory {
    return { started: [...this.memory.started], grabbed: [...this.memory.grabbed], switchStance: this.memory.switchStance };
  }

  restore(m: PlayerMemory): void {
    this.memory = { started: [...m.started], grabbed: [...m.grabbed], switchStance: m.switchStance };
  }

  /** Taking over an earlier run midway: the tricks already behind the rider were done long ago. */
  takeOver(): void {
    this.core.readState(this.state);
    const z = this.state[this.P * 13 + 2];
    (this.options.tricks ?? []).forEach((tr, i) => {
      if (z > tr.at) this.memory.started[i] = -1e9;
    });
  }

  /** Where the player aims across the run at z: the next gate's middle, else the centre line. */
  private aimAt(z: number): number {
    const g = (this.core.bundle.scene.course?.gates ?? []).find((gate) => gate.left[2] > z - 2);
    return g ? (g.left[0] + g.right[0]) / 2 : 0;
  }

  /** One frame at step k: the sticks and buttons for the next 8 steps, then those steps. */
  frame(take: Take, k: number): void {
    const { core, state, sticks, P, BOARD, LEAN, CROUCH, BEND, TWIST, options: o } = this;
    const mem = this.memory;
    const tricks = o.tricks ?? [];
    const EXT0 = o.ext ?? -1, EXT_T0 = o.extT ?? 0.15, LAND0 = o.land ?? 0, LAND_T0 = o.landT ?? 1.8, AIR_BEND0 = o.airBend ?? 0;
    const GAIN = o.gain ?? 4, LOOK = o.look ?? 12, TOE0 = o.toe0 ?? 0.6, HEEL = o.heel ?? 0.5;
    core.readState(state);
    const x = state[P * 13], z = state[P * 13 + 2], vx = state[P * 13 + 7], vz = state[P * 13 + 9];
    const t = k * core.dt;
    sticks.fill(0);
    // Steering: the heading the aim asks for against the heading the rider has; heels (-) turn
    // toward +x for a regular rider with the nose down the run. The board answers the toes less
    // than the heels (the ankles have less room that way), so toe commands start beyond a dead band.
    const want = Math.atan2(this.aimAt(z + LOOK) - x, LOOK + 13);
    const have = Math.atan2(vx, Math.max(1, vz));
    // Riding switch (tail first, after a 180) the edges turn the other way.
    const q = BOARD * 13 + 3, qx = state[q], qy = state[q + 1], qz = state[q + 2], qw = state[q + 3];
    const noseX = 1 - 2 * (qy * qy + qz * qz), noseZ = 2 * (qx * qz - qw * qy);
    // The stance changes only once the board points clearly along the way it goes (not mid-spin).
    const along = (noseX * vx + noseZ * vz) / Math.max(1e-6, Math.hypot(noseX, noseZ) * Math.hypot(vx, vz));
    if (Math.abs(along) > 0.8) mem.switchStance = along < 0;
    const u = Math.max(-1, Math.min(1, -GAIN * (want - have))) * (mem.switchStance ? -1 : 1);
    if (t > 1.5) sticks[LEAN] = u > 0.02 ? Math.min(1, TOE0 + (1 - TOE0) * u) : HEEL * u;
    // An ollie: 0.45 s of deep crouch, EXT_T s springing up, then the landing crouch; the board is
    // left alone (no lean) until it is down.
    for (let i = 0; i < tricks.length; i++) {
      const tr = tricks[i];
      const EXT = tr.ext ?? EXT0, EXT_T = tr.extT ?? EXT_T0, LAND = tr.land ?? LAND0, LAND_T = tr.landT ?? LAND_T0, AIR_BEND = tr.airBend ?? AIR_BEND0;
      mem.started[i] ??= -1;
      mem.grabbed[i] ??= 0;
      if (mem.started[i] < 0 && mem.started[i] !== -1e9 && z > tr.at) mem.started[i] = t;
      const since = mem.started[i] === -1 ? -1 : t - mem.started[i];
      if (since < 0) continue;
      // After the landing crouch the steering comes back over a second (a player lets the board settle).
      if (since > LAND_T) {
        sticks[LEAN] *= Math.min(1, (since - LAND_T) / 1);
        continue;
      }
      sticks[CROUCH] = since < 0.45 ? 1 : since < 0.45 + EXT_T ? EXT : LAND;
      if (since > 0.3) {
        sticks[LEAN] = 0;
        sticks[BEND] = AIR_BEND;
      }
      const spin = tr.spin ?? 0;
      if (spin !== 0) sticks[TWIST] = since < 0.45 ? -(tr.wind ?? 0.5) * spin : since < LAND_T - 0.3 ? spin : 0;
      if (tr.grab && mem.grabbed[i] === 0 && since >= (tr.grabAt ?? 0.75)) {
        take.press(tr.grab, 0.5, tr.grabY ?? 1);
        mem.grabbed[i] = 1;
      }
      if (tr.grab && mem.grabbed[i] === 1 && since >= (tr.grabOff ?? 1.3)) {
        take.press('crouch', 0.5, 0.5);
        mem.grabbed[i] = 2;
      }
    }
    take.drive(sticks);
    take.advance(FRAME);
  }
}
