// Motion files: a scene and the palette events that drive it. A motion holds no forces and no
// poses of its own: replaying its events on the same scene gives the same states, bit for bit.
//
// Timing rule: an event at time t takes effect before the step that starts at k * dt, where
// k = round(t / dt). Events at the same step apply in file order.
import type { Static } from '@sinclair/typebox';
import { fieldPath, ModelError, readDocument } from './check';
import type { PaletteDef } from './palette';
import { ControlTrack } from './controlTrack';
import { MAX_EVENTS, MOTION_FORMAT, MOTION_VERSION, MotionFile, type MotionEvent as MotionEventSchema } from './schema/motion';

export { MAX_EVENTS, MOTION_FORMAT, MOTION_VERSION };
export const MAX_MOTION_BYTES = 256 * 1024;

export type MotionEvent = Static<typeof MotionEventSchema>;

export interface Motion {
  scene: string;
  name: string;
  events: MotionEvent[];
  /** Simulated seconds to run; defaults to the scene's duration. */
  duration?: number;
  /** Recorded continuous controls, per palette channel id (the file form: sim/ControlTrack.ts). */
  controls?: Record<string, number[]>;
}

export function parseMotion(source: string, text: string): Motion {
  if (text.length > MAX_MOTION_BYTES) throw new ModelError(source, '', `larger than ${MAX_MOTION_BYTES / 1024} KiB: not a motion file`);
  const doc = readDocument(source, text, MotionFile, MOTION_FORMAT, MOTION_VERSION);
  const events = doc.events.map((e): MotionEvent => ({ t: e.t, action: e.action, x: e.x, y: e.y }));
  for (let i = 1; i < events.length; i++)
    if (events[i].t < events[i - 1].t)
      throw new ModelError(source, fieldPath('events', i, 't'), `events must be in time order (${events[i].t} < ${events[i - 1].t})`);
  const motion: Motion = { scene: doc.scene, name: doc.name ?? 'untitled', events, duration: doc.duration };
  if (doc.controls && Object.keys(doc.controls).length > 0) motion.controls = doc.controls;
  return motion;
}

/** Checks every event names an action of the scene's palette, and the controls its channels. */
export function checkMotionActions(source: string, motion: Motion, palette: PaletteDef): void {
  if (motion.controls) controlTrackOf(source, motion, palette);
  motion.events.forEach((e, i) => {
    if (!palette.action(e.action))
      throw new ModelError(source, `events[${i}].action`, `"${e.action}" is not a button of the ${palette.sport} palette (${palette.actions.map((a) => a.id).join(', ')})`);
  });
}

/** The motion's control track, checked against the palette's channels (empty without controls). */
export function controlTrackOf(source: string, motion: Motion, palette: PaletteDef): ControlTrack {
  return motion.controls ? ControlTrack.fromJson(source, motion.controls, palette.channels.map((c) => c.id)) : new ControlTrack();
}

/** A new time for event `i`: snapped to the step `dt` and kept between its neighbours' times (0 and
 *  `end` at the ends), so the order of the events never changes. */
export function clampEventTime(events: readonly MotionEvent[], i: number, t: number, dt: number, end: number): number {
  const lo = i > 0 ? events[i - 1].t : 0;
  const hi = i + 1 < events.length ? events[i + 1].t : end;
  return Math.min(hi, Math.max(lo, Number((Math.round(t / dt) * dt).toFixed(6))));
}

export function serializeMotion(motion: Motion): string {
  const out: Record<string, unknown> = { format: MOTION_FORMAT, version: MOTION_VERSION, scene: motion.scene, name: motion.name };
  if (motion.duration !== undefined) out.duration = motion.duration;
  out.events = motion.events.map((e) => ({ t: e.t, action: e.action, x: e.x, y: e.y }));
  if (!motion.controls) return JSON.stringify(out, null, 2) + '\n';
  // The controls' arrays on one line each: a file of thousands of numbers stays readable.
  out.controls = motion.controls;
  const text = JSON.stringify(out, (key, value) => (key !== '' && Array.isArray(value) && value.every((v) => typeof v === 'number') ? `@@${JSON.stringify(value)}@@` : value), 2);
  return text.replace(/"@@(\[[^"]*\])@@"/g, '$1') + '\n';
}
