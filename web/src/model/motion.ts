// Motion files: a scene and the palette events that drive it. A motion holds no forces and no
// poses of its own: replaying its events on the same scene gives the same states, bit for bit.
//
// Timing rule: an event at time t takes effect before the step that starts at k * dt, where
// k = round(t / dt). Events at the same step apply in file order.
import { Field, ModelError, parseJson } from './check';
import type { PaletteDef } from './palette';

export const MOTION_FORMAT = 'airtime-motion';
export const MOTION_VERSION = 1;
export const MAX_EVENTS = 500;
export const MAX_MOTION_BYTES = 256 * 1024;

export interface MotionEvent {
  t: number;
  action: string;
  x: number;
  y: number;
}

export interface Motion {
  scene: string;
  name: string;
  events: MotionEvent[];
  /** Simulated seconds to run; defaults to the scene's duration. */
  duration?: number;
}

export function parseMotion(source: string, text: string): Motion {
  if (text.length > MAX_MOTION_BYTES) throw new ModelError(source, '', `larger than ${MAX_MOTION_BYTES / 1024} KiB: not a motion file`);
  return readMotion(parseJson(source, text));
}

export function readMotion(root: Field): Motion {
  root.header(MOTION_FORMAT, MOTION_VERSION);
  root.object(['format', 'version', 'scene', 'name', 'events', 'duration', 'judge', 'notes']);
  const scene = root.get('scene').string(64);
  if (!/^[a-z0-9][a-z0-9-]*$/.test(scene)) root.get('scene').fail('scene ids are lower-case letters, digits and dashes');
  const events = root.get('events').array(0, MAX_EVENTS).map((f): MotionEvent => {
    f.object(['t', 'action', 'x', 'y']);
    return {
      t: f.get('t').number(0, 600),
      action: f.get('action').string(64),
      x: f.get('x').number(0, 1),
      y: f.get('y').number(0, 1),
    };
  });
  for (let i = 1; i < events.length; i++)
    if (events[i].t < events[i - 1].t) root.get('events').array()[i].get('t').fail(`events must be in time order (${events[i].t} < ${events[i - 1].t})`);
  return {
    scene,
    name: root.opt('name')?.string(120) ?? 'untitled',
    events,
    duration: root.opt('duration')?.number(0.1, 600),
  };
}

/** Checks every event names an action of the scene's palette. */
export function checkMotionActions(source: string, motion: Motion, palette: PaletteDef): void {
  motion.events.forEach((e, i) => {
    if (!palette.action(e.action))
      throw new ModelError(source, `events[${i}].action`, `"${e.action}" is not a button of the ${palette.sport} palette (${palette.actions.map((a) => a.id).join(', ')})`);
  });
}

export function serializeMotion(motion: Motion): string {
  const out: Record<string, unknown> = { format: MOTION_FORMAT, version: MOTION_VERSION, scene: motion.scene, name: motion.name };
  if (motion.duration !== undefined) out.duration = motion.duration;
  out.events = motion.events.map((e) => ({ t: e.t, action: e.action, x: e.x, y: e.y }));
  return JSON.stringify(out, null, 2) + '\n';
}
