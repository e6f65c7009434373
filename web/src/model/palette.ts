// Palette files (public/models/palettes/*.json): one button per action. An action is a partial pose
// (dof targets in degrees), an interpolation duration, an optional balance setting and an optional
// start placement; the press position (x, y) in [0,1]^2 inside the button sets the action's two
// parameters through its "params" mappings. See docs/model-format.md.
import type { CharacterDef } from './character';
import type { Static } from '@sinclair/typebox';
import { fieldPath, ModelError, readDocument } from './check';
import { PALETTE_FORMAT, PaletteFile, type Effect } from './schema/palette';

/** What one (x, y) axis of a button drives, linearly from range[0] at 0 to range[1] at 1; a 'start'
 *  effect's range is metres along the placement's run (down an in-run). */
export type ParamEffect = Static<typeof Effect>;

export interface AxisDef {
  label: string;
  effects: ParamEffect[];
}

export interface ActionDef {
  id: string;
  label: string;
  note: string;
  /** Applied only when the action fires at time 0: where the character starts. */
  placement?: string;
  duration: number;
  /** Degrees per dof id. */
  pose: Record<string, number>;
  /** Balance controller: on with a CoM target (m forward of the support centre), or off. */
  balance?: { enabled: boolean; forward: number; lateral: number };
  /** Grips (by name) this action holds (true) or lets go (false); the others stay as they are. */
  grips: Record<string, boolean>;
  /** Turns the scene's stabilizer on (true) or off (false); undefined leaves it. */
  stabilizer?: boolean;
  x: AxisDef;
  y: AxisDef;
}

/** One drive of a continuous channel: offsets at +1 and -1 (deg on a dof, m on the balance target). */
export type ChannelDriveDef =
  | { dof: string; plus: number; minus: number }
  | { balance: 'forward'; plus: number; minus: number };

export interface ChannelDef {
  id: string;
  label: string;
  drives: ChannelDriveDef[];
}

export interface PaletteDef {
  id: string;
  sport: string;
  columns: number;
  /** The action a new, empty take starts with at t = 0, if any. */
  startAction?: string;
  actions: ActionDef[];
  /** Continuous controls; channel i is the core's channel i. */
  channels: ChannelDef[];
  action(id: string): ActionDef | undefined;
}

/** An action with its parameters applied: what the simulation is told at the event's step. */
export interface ResolvedAction {
  placement?: string;
  duration: number;
  /** Radians per dof in ABI order; NaN keeps that dof's current target. */
  targets: Float64Array;
  balance?: { enabled: boolean; forward: number; lateral: number };
  /** Per dof; NaN keeps the current scale. Undefined when the action sets none. */
  gainScale?: Float64Array;
  /** Per grip of the character: 1 hold, 0 let go, NaN keep. Undefined when the action sets none. */
  grips?: Float64Array;
  /** Metres along the placement's run from its position (a 'start' effect). */
  startOffset?: number;
  /** The scene's stabilizer on or off; undefined leaves it. */
  stabilizer?: boolean;
}

const DEG = Math.PI / 180;

export function parsePalette(file: string, text: string, character: CharacterDef): PaletteDef {
  const doc = readDocument(file, text, PaletteFile, PALETTE_FORMAT, 1);
  const fail = (problem: string, ...path: (string | number)[]): never => {
    throw new ModelError(file, fieldPath(...path), problem);
  };
  const dofIds = new Set(character.dofs.map((d) => d.id));
  const dofRef = (id: string, ...path: (string | number)[]) => {
    if (!dofIds.has(id)) fail(`no dof "${id}" in character "${character.name}"`, ...path);
    return id;
  };
  const actions = doc.actions.map((a, i): ActionDef => {
    const at = ['actions', i] as const;
    const pose: Record<string, number> = {};
    for (const [id, deg] of Object.entries(a.pose ?? {})) pose[dofRef(id, ...at, 'pose', id)] = deg;
    let balance: ActionDef['balance'];
    if (a.balance) {
      balance = { enabled: a.balance.enabled, forward: a.balance.forward ?? 0, lateral: a.balance.lateral ?? 0 };
      if (balance.enabled && !character.balance) fail(`character "${character.name}" has no balance controller`, ...at, 'balance');
    }
    const axis = (key: 'x' | 'y'): AxisDef => ({
      label: a[key].label,
      effects: (a[key].effects ?? []).map((e, k): ParamEffect => {
        const ep = [...at, key, 'effects', k] as const;
        if (e.kind === 'start') {
          if (a.placement === undefined) fail('a start effect needs the action to have a placement', ...ep);
          return { kind: e.kind, range: [e.range[0], e.range[1]] };
        }
        if (e.kind === 'duration' || e.kind === 'balance') return { kind: e.kind, range: [e.range[0], e.range[1]] };
        if (e.kind === 'gainScale') return { kind: e.kind, dofs: e.dofs.map((id, d) => dofRef(id, ...ep, 'dofs', d)), range: [e.range[0], e.range[1]] };
        const dofs: Record<string, [number, number]> = {};
        for (const [id, r] of Object.entries(e.dofs)) dofs[dofRef(id, ...ep, 'dofs', id)] = [r[0], r[1]];
        return { kind: e.kind, dofs };
      }),
    });
    const x = axis('x'), y = axis('y');
    const grips: Record<string, boolean> = {};
    for (const [name, hold] of Object.entries(a.grips ?? {})) {
      if (!character.grips.some((g) => g.name === name))
        fail(`no grip "${name}" in character "${character.name}" (grips: ${character.grips.map((g) => g.name).join(', ') || 'none'})`, ...at, 'grips', name);
      grips[name] = hold;
    }
    return { id: a.id, label: a.label, note: a.note ?? '', placement: a.placement, duration: a.duration, pose, balance, grips, stabilizer: a.stabilizer, x, y };
  });
  const seen = new Set<string>();
  actions.forEach((a, i) => {
    if (seen.has(a.id)) fail(`duplicate action id "${a.id}"`, 'actions', i, 'id');
    seen.add(a.id);
  });
  const channels = (doc.channels ?? []).map((c, i): ChannelDef => ({
    id: c.id,
    label: c.label,
    drives: c.drives.map((d, k): ChannelDriveDef => {
      if ('dof' in d) return { dof: dofRef(d.dof, 'channels', i, 'drives', k, 'dof'), plus: d.plus, minus: d.minus };
      if (!character.balance) fail(`character "${character.name}" has no balance controller`, 'channels', i, 'drives', k, 'balance');
      return { balance: d.balance, plus: d.plus, minus: d.minus };
    }),
  }));
  // Channels and actions share one namespace (`seen` holds the action ids).
  channels.forEach((c, i) => {
    if (seen.has(c.id)) fail(`duplicate id "${c.id}" (channels and actions share one namespace)`, 'channels', i, 'id');
    seen.add(c.id);
  });
  const byId = new Map(actions.map((a) => [a.id, a]));
  if (doc.startAction !== undefined && !byId.has(doc.startAction)) fail(`"${doc.startAction}" is not one of the palette's actions`, 'startAction');
  return { id: doc.id, sport: doc.sport, columns: doc.columns, startAction: doc.startAction, actions, channels, action: (id) => byId.get(id) };
}

export function checkPlacements(file: string, palette: PaletteDef, placements: Record<string, { run?: unknown }>): void {
  palette.actions.forEach((a, i) => {
    if (a.placement && !(a.placement in placements))
      throw new ModelError(file, `actions[${i}].placement`, `the scene has no placement "${a.placement}"`);
    const starts = [...a.x.effects, ...a.y.effects].some((e) => e.kind === 'start');
    if (starts && !placements[a.placement!].run)
      throw new ModelError(file, `actions[${i}]`, `a start effect moves along placement "${a.placement}"'s run, and it has none`);
  });
}

const lerp = (range: [number, number], t: number) => range[0] + (range[1] - range[0]) * t;

/** Applies a press at (x, y) in [0,1]^2 to an action: the exact values the simulation receives. */
export function resolveAction(action: ActionDef, x: number, y: number, character: CharacterDef): ResolvedAction {
  const targets = new Float64Array(character.dofs.length).fill(NaN);
  for (const [id, deg] of Object.entries(action.pose)) targets[character.dofIndex(id)] = deg * DEG;
  let duration = action.duration;
  let balance = action.balance ? { ...action.balance } : undefined;
  let gainScale: Float64Array | undefined;
  let startOffset: number | undefined;
  const apply = (axis: AxisDef, t: number) => {
    for (const e of axis.effects) {
      if (e.kind === 'duration') duration = lerp(e.range, t);
      else if (e.kind === 'balance') balance = { enabled: true, lateral: balance?.lateral ?? 0, forward: lerp(e.range, t) };
      else if (e.kind === 'start') startOffset = lerp(e.range, t);
      else if (e.kind === 'dofs') for (const [id, r] of Object.entries(e.dofs)) targets[character.dofIndex(id)] = lerp(r, t) * DEG;
      else {
        gainScale ??= new Float64Array(character.dofs.length).fill(NaN);
        for (const id of e.dofs) gainScale[character.dofIndex(id)] = lerp(e.range, t);
      }
    }
  };
  apply(action.x, x);
  apply(action.y, y);
  let grips: Float64Array | undefined;
  if (Object.keys(action.grips).length > 0) {
    grips = new Float64Array(character.grips.length).fill(NaN);
    character.grips.forEach((g, i) => {
      if (g.name in action.grips) grips![i] = action.grips[g.name] ? 1 : 0;
    });
  }
  return { placement: action.placement, duration, targets, balance, gainScale, grips, startOffset, stabilizer: action.stabilizer };
}
