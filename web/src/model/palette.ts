// Palette files (public/models/palettes/*.json): one button per action. An action is a partial pose
// (dof targets in degrees), an interpolation duration, an optional balance setting and an optional
// start placement; the press position (x, y) in [0,1]^2 inside the button sets the action's two
// parameters through its "params" mappings. See docs/model-format.md.
import type { CharacterDef } from './character';
import { Field, ModelError, parseJson } from './check';

/** What one (x, y) axis of a button drives, linearly from range[0] at 0 to range[1] at 1. */
export type ParamEffect =
  | { kind: 'duration'; range: [number, number] }
  | { kind: 'balance'; range: [number, number] }
  | { kind: 'dofs'; dofs: Record<string, [number, number]> }
  | { kind: 'gainScale'; dofs: string[]; range: [number, number] }
  /** Metres along the placement's run (down an in-run): where a start action puts the character. */
  | { kind: 'start'; range: [number, number] };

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
  x: AxisDef;
  y: AxisDef;
}

export interface PaletteDef {
  id: string;
  sport: string;
  columns: number;
  actions: ActionDef[];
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
}

const DEG = Math.PI / 180;

export function parsePalette(file: string, text: string, character: CharacterDef): PaletteDef {
  const root = parseJson(file, text);
  root.header('airtime-palette', 1); // before the field check: a wrong kind of file should say so
  root.object(['format', 'version', 'id', 'sport', 'description', 'columns', 'actions']);
  const dofIds = new Set(character.dofs.map((d) => d.id));
  const dofRef = (f: Field, id: string) => {
    if (!dofIds.has(id)) f.fail(`no dof "${id}" in character "${character.name}"`);
  };
  const actionFields = root.get('actions').array(1, 32);
  const actions = actionFields.map((f): ActionDef => {
    f.object(['id', 'label', 'note', 'placement', 'duration', 'pose', 'balance', 'grips', 'x', 'y']);
    const pose: Record<string, number> = {};
    const pf = f.opt('pose');
    if (pf) for (const id of pf.keys()) {
      dofRef(pf.get(id), id);
      pose[id] = pf.get(id).number(-360, 360);
    }
    let balance: ActionDef['balance'];
    const bf = f.opt('balance');
    if (bf) {
      bf.object(['enabled', 'forward', 'lateral']);
      balance = {
        enabled: bf.get('enabled').boolean(),
        forward: bf.opt('forward')?.number(-1, 1) ?? 0,
        lateral: bf.opt('lateral')?.number(-1, 1) ?? 0,
      };
      if (balance.enabled && !character.balance) bf.fail(`character "${character.name}" has no balance controller`);
    }
    const axis = (key: 'x' | 'y'): AxisDef => {
      const af = f.get(key).object(['label', 'effects']);
      const effects = (af.opt('effects')?.array(0, 8) ?? []).map((ef): ParamEffect => {
        ef.object(['kind', 'range', 'dofs']);
        const kind = ef.get('kind').oneOf(['duration', 'balance', 'dofs', 'gainScale', 'start'] as const);
        if (kind === 'start') {
          if (!f.has('placement')) ef.fail('a start effect needs the action to have a placement');
          const range = ef.get('range').vec(2) as [number, number];
          if (range.some((v) => v < 0 || v > 500)) ef.get('range').fail('start offsets must be within [0, 500] m');
          return { kind, range };
        }
        if (kind === 'duration') {
          const range = ef.get('range').vec(2) as [number, number];
          if (range.some((v) => v < 0 || v > 10)) ef.get('range').fail('durations must be within [0, 10] s');
          return { kind, range };
        }
        if (kind === 'balance') return { kind, range: ef.get('range').vec(2) as [number, number] };
        if (kind === 'gainScale') {
          const dofs = ef.get('dofs').array(1).map((d) => {
            const id = d.string();
            dofRef(d, id);
            return id;
          });
          const range = ef.get('range').vec(2) as [number, number];
          if (range.some((v) => v < 0 || v > 10)) ef.get('range').fail('gain scales must be within [0, 10]');
          return { kind, dofs, range };
        }
        const df = ef.get('dofs');
        const dofs: Record<string, [number, number]> = {};
        for (const id of df.keys()) {
          dofRef(df.get(id), id);
          dofs[id] = df.get(id).vec(2) as [number, number];
        }
        return { kind, dofs };
      });
      return { label: af.get('label').string(), effects };
    };
    const grips: Record<string, boolean> = {};
    const gf = f.opt('grips');
    if (gf) for (const name of gf.keys()) {
      if (!character.grips.some((g) => g.name === name))
        gf.get(name).fail(`no grip "${name}" in character "${character.name}" (grips: ${character.grips.map((g) => g.name).join(', ') || 'none'})`);
      grips[name] = gf.get(name).boolean();
    }
    const placement = f.opt('placement')?.string();
    return {
      id: f.get('id').string(),
      label: f.get('label').string(),
      note: f.opt('note')?.string() ?? '',
      placement,
      duration: f.get('duration').number(0, 10),
      pose,
      balance,
      grips,
      x: axis('x'),
      y: axis('y'),
    };
  });
  const seen = new Set<string>();
  actions.forEach((a, i) => {
    if (seen.has(a.id)) actionFields[i].get('id').fail(`duplicate action id "${a.id}"`);
    seen.add(a.id);
  });
  const byId = new Map(actions.map((a) => [a.id, a]));
  return {
    id: root.get('id').string(),
    sport: root.get('sport').string(),
    columns: root.get('columns').integer(1, 12),
    actions,
    action: (id) => byId.get(id),
  };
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
  return { placement: action.placement, duration, targets, balance, gainScale, grips, startOffset };
}
