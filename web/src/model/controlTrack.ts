// Recorded continuous controls (a gamepad's sticks): per step, the channels whose value changed.
// Values are kept as integers q in [-CONTROL_SCALE, CONTROL_SCALE] and applied as q / CONTROL_SCALE,
// so the value a live run used is exactly the value a file, a link or the CLI replays (a stick
// read to 0.01 is finer than a thumb). A change at step k applies before the step that starts at
// k * dt, after that step's palette events (MotionPlayer's rule).
//
// In a motion file a track is one array per channel id of [steps since the channel's previous
// change, q] pairs, which deflates well for links: {"lean": [0, 0, 120, 35, 8, 40], ...}.
import { fieldPath, ModelError } from './check';

export const CONTROL_SCALE = 100;
/** Changes a track holds at most (two minutes of four sticks moving every frame is about 29,000). */
export const MAX_CONTROL_CHANGES = 100_000;

/** A stick value in [-1, 1] as the integer the track keeps. */
export function quantizeControl(value: number): number {
  if (!Number.isFinite(value)) return 0;
  return Math.max(-CONTROL_SCALE, Math.min(CONTROL_SCALE, Math.round(value * CONTROL_SCALE)));
}

export class ControlTrack {
  private stepAt: Int32Array;
  private channelAt: Uint8Array;
  private valueAt: Int16Array;
  private count = 0;

  constructor(capacity = 256) {
    this.stepAt = new Int32Array(capacity);
    this.channelAt = new Uint8Array(capacity);
    this.valueAt = new Int16Array(capacity);
  }

  get length(): number {
    return this.count;
  }
  step(i: number): number {
    return this.stepAt[i];
  }
  channel(i: number): number {
    return this.channelAt[i];
  }
  value(i: number): number {
    return this.valueAt[i];
  }

  /** Appends a change; changes come in step order (the caller's job). Grows by doubling. */
  push(step: number, channel: number, q: number): void {
    if (this.count > 0 && step < this.stepAt[this.count - 1]) throw new RangeError('control changes must come in step order');
    if (this.count >= MAX_CONTROL_CHANGES) throw new RangeError(`a control track holds at most ${MAX_CONTROL_CHANGES} changes`);
    if (this.count === this.stepAt.length) this.grow();
    this.stepAt[this.count] = step;
    this.channelAt[this.count] = channel;
    this.valueAt[this.count] = q;
    this.count += 1;
  }

  /** The index of the first change after `step` (binary search). */
  firstAfter(step: number): number {
    let lo = 0, hi = this.count;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (this.stepAt[mid] <= step) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }

  /** Drops the changes after `step` (the take goes on live from there). */
  truncateAfter(step: number): void {
    this.count = this.firstAfter(step);
  }

  /** Each channel's value in force after the changes up to `step` (0 before any), into out. */
  valuesAt(step: number, out: Int16Array): void {
    out.fill(0);
    const end = this.firstAfter(step);
    for (let i = 0; i < end; i++) out[this.channelAt[i]] = this.valueAt[i];
  }

  copy(): ControlTrack {
    const t = new ControlTrack(Math.max(16, this.count));
    t.stepAt.set(this.stepAt.subarray(0, this.count));
    t.channelAt.set(this.channelAt.subarray(0, this.count));
    t.valueAt.set(this.valueAt.subarray(0, this.count));
    t.count = this.count;
    return t;
  }

  /** The file form: per channel id, [steps since that channel's previous change, q] pairs. */
  toJson(channelIds: readonly string[]): Record<string, number[]> {
    const out: Record<string, number[]> = {};
    const last = new Array<number>(channelIds.length).fill(0);
    for (let i = 0; i < this.count; i++) {
      const c = this.channelAt[i];
      (out[channelIds[c]] ??= []).push(this.stepAt[i] - last[c], this.valueAt[i]);
      last[c] = this.stepAt[i];
    }
    return out;
  }

  /** Reads the file form; `source` and the field path name what is wrong in a broken file. */
  static fromJson(source: string, json: Record<string, number[]>, channelIds: readonly string[]): ControlTrack {
    const streams: { channel: number; steps: number[]; values: number[] }[] = [];
    let total = 0;
    for (const [id, pairs] of Object.entries(json)) {
      const channel = channelIds.indexOf(id);
      const where = (i?: number) => (i === undefined ? fieldPath('controls', id) : fieldPath('controls', id, i));
      if (channel < 0) throw new ModelError(source, where(), `"${id}" is not a channel of this palette (${channelIds.join(', ') || 'it has none'})`);
      if (!Array.isArray(pairs) || pairs.length % 2 !== 0) throw new ModelError(source, where(), 'must be [steps, value] pairs: an even number of integers');
      const steps: number[] = [], values: number[] = [];
      let at = 0;
      for (let i = 0; i < pairs.length; i += 2) {
        const d = pairs[i], q = pairs[i + 1];
        if (!Number.isInteger(d) || d < 0) throw new ModelError(source, where(i), `steps since the previous change must be a whole number >= 0, not ${d}`);
        if (!Number.isInteger(q) || Math.abs(q) > CONTROL_SCALE) throw new ModelError(source, where(i + 1), `a value must be a whole number from ${-CONTROL_SCALE} to ${CONTROL_SCALE}, not ${q}`);
        at += d;
        steps.push(at);
        values.push(q);
      }
      total += steps.length;
      streams.push({ channel, steps, values });
    }
    if (total > MAX_CONTROL_CHANGES) throw new ModelError(source, 'controls', `holds ${total} changes, more than ${MAX_CONTROL_CHANGES}`);
    // Merged by step, and within a step by channel order (the order they are applied in).
    streams.sort((a, b) => a.channel - b.channel);
    const track = new ControlTrack(Math.max(16, total));
    const next = streams.map(() => 0);
    for (let n = 0; n < total; n++) {
      let best = -1;
      for (let s = 0; s < streams.length; s++) {
        if (next[s] >= streams[s].steps.length) continue;
        if (best < 0 || streams[s].steps[next[s]] < streams[best].steps[next[best]]) best = s;
      }
      const st = streams[best];
      track.push(st.steps[next[best]], st.channel, st.values[next[best]]);
      next[best] += 1;
    }
    return track;
  }

  private grow(): void {
    const n = this.stepAt.length * 2;
    const s = new Int32Array(n), c = new Uint8Array(n), v = new Int16Array(n);
    s.set(this.stepAt);
    c.set(this.channelAt);
    v.set(this.valueAt);
    this.stepAt = s;
    this.channelAt = c;
    this.valueAt = v;
  }
}
