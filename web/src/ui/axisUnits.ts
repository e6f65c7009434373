// What a palette button's axis does in real units, written from the palette file's effects, for the
// button's tooltip and accessible description: "arm position: shoulder flex 0–180°".
import type { AxisDef, ParamEffect } from '../model/palette';

const num = (v: number) => String(Number(v.toFixed(3))).replace('-', '−');
const span = (r: readonly number[], unit: string) => `${num(r[0])}–${num(r[1])}${unit}`;

/** "hip_l.flex" reads "hip flex": left and right are one name. */
const dofName = (id: string) => {
  const [joint, axis] = id.split('.');
  return `${joint.replace(/_[lr]$/, '')} ${axis ?? ''}`.trim();
};

/** "hip_l.flex" and "hip_r.flex" with the same range read as one "hip flex". */
function dofsText(dofs: Record<string, readonly number[]>): string {
  const groups = new Map<string, { name: string; range: readonly number[] }>();
  for (const [id, range] of Object.entries(dofs)) {
    const name = dofName(id);
    const key = `${name}|${range[0]}|${range[1]}`;
    if (!groups.has(key)) groups.set(key, { name, range });
  }
  return [...groups.values()].map((g) => `${g.name} ${span(g.range, '°')}`).join(', ');
}

function effectText(e: ParamEffect): string {
  switch (e.kind) {
    case 'dofs': return dofsText(e.dofs);
    case 'duration': return `${span(e.range, ' s')} to reach the pose`;
    case 'balance': return `centre of mass ${span(e.range, ' m')} forward of the feet`;
    case 'gainScale': return `servo gains ×${span(e.range, '')} on ${[...new Set(e.dofs.map(dofName))].join(', ')}`;
    case 'start': return `start ${span(e.range, ' m')} down the run`;
  }
}

/** The axis's label and, after a colon, what it drives from 0 to 1 ("–" axes drive nothing). */
export function axisUnits(axis: AxisDef): string {
  const parts = axis.effects.map(effectText);
  return parts.length ? `${axis.label}: ${parts.join('; ')}` : axis.label;
}
