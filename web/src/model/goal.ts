// A challenge's goal, carried by a share link beside its motion (`#motion=...&goal=...`): what the
// receiver must do, never whether it was done. The page (and `airtime check`) decides that by
// judging the take it simulates itself, so a forged link cannot mark a goal met: a goal has no
// field that could say so, and an unknown field is refused.
import { ModelError } from './check';

export interface Goal {
  /** The stunt to do, as the sport's judge names it (205C, bLTL, bs360-indy). */
  stunt?: string;
  /** Degrees: the entry into water, or the landing, at most this far from vertical. */
  within?: number;
  /** Gates to pass on a course (a ride). */
  gates?: number;
  /** Seconds: the gates passed by then. */
  seconds?: number;
}

export const GOAL_KEY = 'goal';
const SOURCE = 'challenge link';
const FIELDS: Record<keyof Goal, 'string' | 'number'> = { stunt: 'string', within: 'number', gates: 'number', seconds: 'number' };

/** A goal from JSON text, checked: known fields of the right types, sensible ranges, at least one aim. */
export function parseGoal(text: string): Goal {
  let doc: unknown;
  try {
    doc = JSON.parse(text);
  } catch {
    throw new ModelError(SOURCE, 'goal', 'is not JSON (was the link cut or edited?)');
  }
  if (typeof doc !== 'object' || doc === null || Array.isArray(doc)) throw new ModelError(SOURCE, 'goal', 'must be an object');
  const goal: Goal = {};
  for (const [k, v] of Object.entries(doc)) {
    const type = FIELDS[k as keyof Goal];
    if (!type) throw new ModelError(SOURCE, `goal.${k}`, `is not a goal field (a goal says what to do: ${Object.keys(FIELDS).join(', ')}; the page checks whether the take does it)`);
    if (typeof v !== type || (type === 'number' && !Number.isFinite(v))) throw new ModelError(SOURCE, `goal.${k}`, `must be a ${type}`);
    (goal as Record<string, unknown>)[k] = v;
  }
  if (goal.stunt !== undefined && !/^[A-Za-z0-9][A-Za-z0-9-]{0,23}$/.test(goal.stunt)) throw new ModelError(SOURCE, 'goal.stunt', 'must be a code of letters, digits and hyphens (205C, bLTL, bs360-indy)');
  if (goal.within !== undefined && !(goal.within > 0 && goal.within <= 90)) throw new ModelError(SOURCE, 'goal.within', 'must be degrees above 0, at most 90');
  if (goal.gates !== undefined && !(Number.isInteger(goal.gates) && goal.gates > 0 && goal.gates <= 1000)) throw new ModelError(SOURCE, 'goal.gates', 'must be a whole number of gates, 1 or more');
  if (goal.seconds !== undefined && !(goal.seconds > 0 && goal.seconds <= 3600)) throw new ModelError(SOURCE, 'goal.seconds', 'must be seconds above 0');
  if (goal.stunt === undefined && goal.gates === undefined) throw new ModelError(SOURCE, 'goal', 'names nothing to do (a stunt or a number of gates)');
  return goal;
}

export function goalToParam(goal: Goal): string {
  return `${GOAL_KEY}=${encodeURIComponent(JSON.stringify(goal))}`;
}

/** The goal in a link or fragment; undefined when it carries none; ModelError when it is broken. */
export function goalFromLink(link: string): Goal | undefined {
  const hash = link.includes('#') ? link.slice(link.indexOf('#') + 1) : link;
  const text = new URLSearchParams(hash).get(GOAL_KEY);
  if (text === null) return undefined;
  if (text.length > 1024) throw new ModelError(SOURCE, 'goal', 'is longer than 1 KiB: not an Airtime goal');
  return parseGoal(text);
}
