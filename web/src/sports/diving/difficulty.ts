// Degree of difficulty of platform dives, FINA's formula DD = A + B + C + D + E as in the
// 2001-2009 handbooks (shared/research/domain-data.md §2.2): the table the paper's era used.
// E (unnatural entry) is taken as 0: its table was not recovered.

export type Group = 'forward' | 'back' | 'reverse' | 'inward';
export type Position = 'A' | 'B' | 'C' | 'D';

/** A for 1 m and 5 m, by half somersaults 0..7. */
const SOMERSAULTS_5M = [0.9, 1.1, 1.2, 1.6, 2.0, 2.4, 2.7, 3.0];

const GROUP_INDEX: Record<Group, number> = { forward: 0, back: 1, reverse: 2, inward: 3 };

/** B by position, then by somersault band (0-1, 1½-2, 2½, 3-3½), then by group. */
const POSITION: Record<Position, (number | null)[][]> = {
  C: [[0.1, 0.1, 0.1, -0.3], [0, 0, 0, 0.1], [0, 0.1, 0, 0.2], [0, 0, 0, 0.3]],
  B: [[0.2, 0.2, 0.2, -0.2], [0.1, 0.3, 0.3, 0.3], [0.2, 0.3, 0.2, 0.5], [0.3, 0.3, 0.3, 0.6]],
  A: [[0.3, 0.3, 0.3, 0.1], [0.4, 0.5, 0.6, 0.8], [0.6, 0.7, 0.6, null], [null, null, null, null]],
  D: [[0.1, 0.1, 0.1, -0.1], [0, -0.1, -0.1, 0.2], [0, -0.1, -0.2, 0.4], [0, 0, 0, null]],
};

function somersaultBand(halfSomersaults: number): number {
  if (halfSomersaults <= 2) return 0;
  if (halfSomersaults <= 4) return 1;
  if (halfSomersaults === 5) return 2;
  return 3;
}

function twists(group: Group, halfSomersaults: number, halfTwists: number): number {
  if (halfTwists === 0) return 0;
  if (group === 'forward') {
    if (halfTwists === 1) return 0.4;
    return 0.6 + 0.2 * (halfTwists - 2);
  }
  if (halfTwists === 1) return halfSomersaults <= 2 ? 0.2 : 0.4;
  const table = [0.4, 0.8, 0.8, 1.2]; // 1, 1½, 2, 2½ twists
  return halfTwists - 2 < table.length ? table[halfTwists - 2] : 1.2 + 0.2 * (halfTwists - 5);
}

function approach(group: Group, halfSomersaults: number): number {
  if (group === 'forward') return 0;
  if (group === 'back') return 0.2;
  if (group === 'reverse') return 0.3;
  return halfSomersaults <= 2 ? 0.6 : 0.5;
}

/** The 5 m platform DD, or undefined for dives the table does not cover. */
export function degreeOfDifficulty5m(group: Group, halfSomersaults: number, halfTwists: number, position: Position): number | undefined {
  if (halfSomersaults < 0 || halfSomersaults >= SOMERSAULTS_5M.length) return undefined;
  const b = POSITION[position][somersaultBand(halfSomersaults)][GROUP_INDEX[group]];
  if (b === null) return undefined;
  const dd = SOMERSAULTS_5M[halfSomersaults] + b + twists(group, halfSomersaults, halfTwists) + approach(group, halfSomersaults);
  return Math.round(dd * 10) / 10;
}

export interface DiveCodeParts {
  group: Group;
  halfSomersaults: number;
  halfTwists: number;
  position: Position;
}

const GROUP_OF_DIGIT: Record<string, Group> = { '1': 'forward', '2': 'back', '3': 'reverse', '4': 'inward' };

/** Splits a FINA dive number and letter ("105B", "5132D"); undefined when it is not one. */
export function parseDiveCode(code: string): DiveCodeParts | undefined {
  const m = /^(?:([1-4])0([1-9])|5([1-4])([1-9])([1-9]))([ABCD])$/.exec(code.toUpperCase());
  if (!m) return undefined;
  return m[1]
    ? { group: GROUP_OF_DIGIT[m[1]], halfSomersaults: Number(m[2]), halfTwists: 0, position: m[6] as Position }
    : { group: GROUP_OF_DIGIT[m[3]], halfSomersaults: Number(m[4]), halfTwists: Number(m[5]), position: m[6] as Position };
}
