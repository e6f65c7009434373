// The palette file format (public/models/palettes/*.json): one button per action. An action is a
// partial pose, an interpolation duration, an optional balance setting, grips and start placement;
// the press position (x, y) in [0, 1]² inside the button sets its two parameters through the
// effects of its x and y axes.
import { Type, type Static } from '@sinclair/typebox';
import { Description, header, Range, Strict, Text, Vector2 } from './common';

export const PALETTE_FORMAT = 'airtime-palette';

const dofId = (description: string) => Text(200, { description });

/** The effect kinds, in the order messages list them. */
export const Effect = Type.Union([
  Strict({
    kind: Type.Literal('duration', { description: 'The time to reach the pose.' }),
    range: Vector2({ description: 's at 0 and at 1.' }, Range(0, 10)),
  }),
  Strict({
    kind: Type.Literal('balance', { description: 'The balance controller\'s centre-of-mass target, forward of the support centre.' }),
    range: Vector2({ description: 'm at 0 and at 1.' }),
  }),
  Strict({
    kind: Type.Literal('dofs', { description: 'Joint targets.' }),
    dofs: Type.Record(Type.String(), Vector2({ description: 'deg at 0 and at 1.' }), { description: 'dof id ("hip_l.flex") to its [deg, deg].' }),
  }),
  Strict({
    kind: Type.Literal('gainScale', { description: 'Scales the servo gains of some dofs (a softer landing).' }),
    dofs: Type.Array(dofId('A dof id.'), { minItems: 1 }),
    range: Vector2({ description: 'The scale at 0 and at 1.' }, Range(0, 10)),
  }),
  Strict({
    kind: Type.Literal('start', { description: 'Where a start action puts the character: metres along its placement\'s run (down an in-run). Needs the action\'s placement, and that placement a run.' }),
    range: Vector2({ description: 'm at 0 and at 1.' }, Range(0, 500)),
  }),
], { description: 'What the axis drives, linearly from range[0] at 0 to range[1] at 1.' });

export const Axis = Strict({
  label: Text(200, { description: 'What the axis does, shown on the button ("–" for nothing).' }),
  effects: Type.Optional(Type.Array(Effect, { maxItems: 8 })),
});

export const Action = Strict({
  id: Text(200, { description: 'Unique in the palette; motion events name it.' }),
  label: Text(200),
  note: Type.Optional(Text(200)),
  placement: Type.Optional(Text(200, { description: 'A placement of the scene, applied when the action fires at t = 0.' })),
  duration: Range(0, 10, 'Default interpolation time (s).'),
  pose: Type.Optional(Type.Record(Type.String(), Range(-360, 360), { description: 'dof id to degrees; dofs not named keep their current targets.' })),
  balance: Type.Optional(Strict({
    enabled: Type.Boolean(),
    forward: Type.Optional(Range(-1, 1, 'm, centre-of-mass target forward of the support centre (default 0).')),
    lateral: Type.Optional(Range(-1, 1, 'm, to the side (default 0).')),
  }, { description: 'Turns the balance controller on with a target, or off. On needs the character\'s balance.' })),
  grips: Type.Optional(Type.Record(Type.String(), Type.Boolean(), { description: 'Grip name to true (hold) or false (let go); grips not named stay as they are.' })),
  stabilizer: Type.Optional(Type.Boolean({ description: 'Turns the scene\'s stabilizer on (true) or off (false), from this step (a recorded event, so a replay does the same); absent: leaves it.' })),
  x: Axis,
  y: Axis,
});

/** What one continuous channel moves: a dof's target (deg) or the balance target (m), as offsets
 *  at the channel's +1 and -1, linear in between (the core's sim_add_channel_drive). */
export const ChannelDrive = Type.Union([
  Strict({
    dof: dofId('The dof whose target the channel offsets.'),
    plus: Range(-360, 360, 'deg added at +1.'),
    minus: Range(-360, 360, 'deg added at -1.'),
  }),
  Strict({
    balance: Type.Literal('forward', { description: 'The balance controller\'s centre-of-mass target, forward of the support centre.' }),
    plus: Range(-1, 1, 'm added at +1.'),
    minus: Range(-1, 1, 'm added at -1.'),
  }),
], { description: 'A dof or the balance target, offset linearly from 0 at a value of 0.' });

/** A continuous control (a stick axis, a trigger): a value in [-1, 1] an input device sets while
 *  the run goes, recorded in the take with its step. */
export const Channel = Strict({
  id: Text(200, { description: 'Unique in the palette; input mappings and takes name it.' }),
  label: Text(200),
  drives: Type.Array(ChannelDrive, { minItems: 1, maxItems: 16 }),
});

export const PaletteFile = Strict({
  ...header(PALETTE_FORMAT, 1),
  id: Text(200),
  sport: Text(200),
  description: Description,
  columns: Type.Integer({ minimum: 1, maximum: 12, description: 'Buttons per row.' }),
  startAction: Type.Optional(Type.String({ maxLength: 64, description: 'An action a new, empty take starts with at t = 0 (x and y 0.5): the stance a driven ride sets off in.' })),
  actions: Type.Array(Action, { minItems: 1, maxItems: 32 }),
  channels: Type.Optional(Type.Array(Channel, { maxItems: 8, description: 'Continuous controls beside the buttons (at most 8, the core\'s SIM_MAX_CHANNELS).' })),
}, {
  title: 'Airtime palette',
  description: 'One button per action (web/src/model/palette.ts, parsePalette). Rules JSON Schema cannot state, which parsePalette and the scene loader also enforce: action ids are unique; every dof and grip named is the character\'s; balance on needs the character\'s balance controller; a placement names one of the scene\'s, and a start effect needs one with a run.',
});

export type PaletteFile = Static<typeof PaletteFile>;
