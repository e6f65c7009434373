// The motion file format (public/models/motions/*.json, Save/Open, share links): a scene and the
// palette events that drive it, nothing else.
import { Type, type Static } from '@sinclair/typebox';
import { header, Strict } from './common';

export const MOTION_FORMAT = 'airtime-motion';
export const MOTION_VERSION = 1;
export const MAX_EVENTS = 500;

export const MotionEvent = Strict({
  t: Type.Number({ minimum: 0, maximum: 600, description: 'Time in seconds from the start.' }),
  action: Type.String({ maxLength: 64, description: 'Id of a button of the scene\'s palette, e.g. "pike".' }),
  x: Type.Number({ minimum: 0, maximum: 1, description: 'Press position in the button: 0 at the left edge, 1 at the right.' }),
  y: Type.Number({ minimum: 0, maximum: 1, description: 'Press position in the button: 0 at the bottom edge, 1 at the top.' }),
});

export const MotionFile = Strict({
  ...header(MOTION_FORMAT, MOTION_VERSION),
  scene: Type.String({
    maxLength: 64,
    pattern: '^[a-z0-9][a-z0-9-]*$',
    description: 'Scene id, as public/models/index.json lists it.',
    errorMessage: 'scene ids are lower-case letters, digits and dashes',
  }),
  name: Type.Optional(Type.String({ maxLength: 120, description: 'Shown on screen; "untitled" when absent.' })),
  duration: Type.Optional(Type.Number({
    minimum: 0.1,
    maximum: 600,
    description: 'Simulated seconds to run; the scene\'s duration when absent. A scene\'s runEnd may end the run sooner.',
  })),
  events: Type.Array(MotionEvent, { maxItems: MAX_EVENTS, description: 'Palette presses, in time order.' }),
  controls: Type.Optional(Type.Record(
    Type.String({ maxLength: 64, pattern: '^[a-z0-9][a-z0-9-]*$' }),
    Type.Array(Type.Integer({ minimum: -100000, maximum: 100000 }), { maxItems: 200000 }),
    { description: 'Recorded continuous controls (a gamepad\'s sticks), one array per palette channel id: [steps since that channel\'s previous change, value x 100] pairs, the value in [-100, 100] applied as value / 100 before the step that starts at that step, after its palette events (web/src/model/controlTrack.ts).' },
  )),
  judge: Type.Optional(Type.Unknown({ description: 'Free-form notes on the expected verdict (ignored by the simulator).' })),
  notes: Type.Optional(Type.Unknown({ description: 'Free-form notes (ignored by the simulator).' })),
}, {
  title: 'Airtime motion',
  description: 'A scene and the palette events that drive it (web/src/model/motion.ts, parseMotion). Replaying the events on the same scene gives the same states, bit for bit. Rules JSON Schema cannot state, which parseMotion also enforces: the file is at most 256 KiB of text; events are in time order (each t >= the previous t); every action is a button of the scene\'s palette. An event at time t takes effect before the step that starts at round(t / dt) * dt; events at the same step apply in file order.',
});

export type MotionFile = Static<typeof MotionFile>;
