// Small helpers for building SVG with createElementNS. Text from model files only ever goes in
// through textContent and setAttribute, never as markup.
export const SVG_NS = 'http://www.w3.org/2000/svg';

export function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number> = {},
  parent?: Element,
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  parent?.appendChild(el);
  return el;
}

export function svgText(text: string, attrs: Record<string, string | number>, parent?: Element): SVGTextElement {
  const el = svg('text', attrs, parent);
  el.textContent = text;
  return el;
}

/** Distinct, readable on dark backgrounds; one per palette action, by position. */
const ACTION_COLORS = [
  '#5ab0ff', '#8f8cff', '#ffb547', '#ff8a5c', '#4fd1a5', '#3cc7d9',
  '#f06d9b', '#c98cf2', '#e8d44d', '#9ad65a', '#ff6b6b', '#7fb3d5',
];

export function actionColor(index: number): string {
  return ACTION_COLORS[((index % ACTION_COLORS.length) + ACTION_COLORS.length) % ACTION_COLORS.length];
}

/** "takeoff forward" -> "TF", "pike" -> "pike": the short marker labels on the timeline. */
export function shortLabel(label: string): string {
  const words = label.split(/[\s\-_]+/).filter((w) => /[A-Za-z0-9]/.test(w));
  if (words.length === 0) return '?';
  if (words.length === 1) return words[0].length <= 5 ? words[0] : words[0].slice(0, 4);
  return words.slice(0, 3).map((w) => w[0].toUpperCase()).join('');
}

/** Greedy word wrap by an estimated character width. */
export function wrapText(text: string, maxChars: number, maxLines: number): string[] {
  const words = text.split(/\s+/).filter(Boolean);
  const lines: string[] = [];
  let line = '';
  for (const w of words) {
    if (!line) line = w;
    else if ((line + ' ' + w).length <= maxChars) line += ' ' + w;
    else {
      lines.push(line);
      line = w;
    }
  }
  if (line) lines.push(line);
  if (lines.length > maxLines) {
    const kept = lines.slice(0, maxLines);
    kept[maxLines - 1] = kept[maxLines - 1].replace(/\s*\S*$/, '') + '…';
    return kept;
  }
  return lines;
}
