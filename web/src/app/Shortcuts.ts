// The keyboard: one table of keys -> commands. The same table handles the keys and writes the
// legend under the panel, so the two cannot disagree. DOM-free apart from `renderLegend`
// (tests/shortcuts.test.ts drives `handleKey` with plain objects).
//
// Rules, in order:
//   - Ctrl/Cmd chords (undo, redo) work anywhere but in a text field; any other chord does nothing;
//   - Esc works everywhere, text fields too (it cancels, closes, deselects);
//   - plain keys do nothing in a text field, a list or a text area, or with a modifier held;
//   - Space and Enter belong to a button (a checkbox, a palette button) that the keyboard focused,
//     which they press. A button the pointer clicked does not keep them: after clicking Retime or
//     Play, Space still places the next event or pauses (the browser would otherwise click that
//     button again). The page says which focus came from the pointer (App tracks it: Chromium's
//     :focus-visible matched a clicked button after an earlier key press).

export type Command =
  | 'play' | 'reset' | 'end' | 'frame' | 'shuttle' | 'loop' | 'view' | 'follow' | 'help' | 'copy' | 'paste' | 'retime' | 'speed' | 'undo' | 'redo' | 'delete' | 'optimize' | 'gallery' | 'escape' | 'checkpoint';

export interface KeySpec {
  /** KeyboardEvent.key, compared in lower case. */
  key: string;
  /** KeyboardEvent.code that also matches (Space whatever the layout). */
  code?: string;
  /** Ctrl (or Cmd) held. */
  mod?: boolean;
  /** Shift must be held (true) or not (false); any when undefined. */
  shift?: boolean;
}

export interface Shortcut {
  /** null: handled by another part of the page (shown in the legend only). */
  command: Command | null;
  /** The keys; a key's index is the command's argument (the speed keys). */
  keys: readonly KeySpec[];
  /** The legend's text for the keys (each key written between '+' and '/' becomes a <kbd>). */
  legendKeys: string;
  /** What the keys do; a key named in it is written {Key}. */
  legend: string;
  /** Shown in the same legend entry as the row before it, after a ' · '. */
  joinPrevious?: boolean;
  /** Works in text fields too (and leaves the key's default action alone). */
  anywhere?: boolean;
}

export const SHORTCUTS: readonly Shortcut[] = [
  { command: 'play', keys: [{ key: ' ', code: 'Space' }], legendKeys: 'Space', legend: 'play / pause' },
  { command: 'reset', keys: [{ key: 'r' }, { key: 'home' }], legendKeys: 'R / Home', legend: 'reset' },
  { command: 'end', keys: [{ key: 'end' }], legendKeys: 'End', legend: 'the end of the run', joinPrevious: true },
  { command: 'retime', keys: [{ key: 't' }], legendKeys: 'T', legend: 'retime (then {Space} per event)' },
  { command: 'speed', keys: [{ key: '1' }, { key: '2' }, { key: '3' }, { key: '4' }], legendKeys: '1–4', legend: 'speed 1 · ½ · ¼ · 1/10' },
  { command: 'undo', keys: [{ key: 'z', mod: true, shift: false }], legendKeys: 'Ctrl+Z', legend: 'undo' },
  { command: 'redo', keys: [{ key: 'z', mod: true, shift: true }, { key: 'y', mod: true }], legendKeys: 'Ctrl+Shift+Z / Ctrl+Y', legend: 'redo', joinPrevious: true },
  { command: 'delete', keys: [{ key: 'delete' }, { key: 'backspace' }], legendKeys: 'Del', legend: 'delete event' },
  { command: 'copy', keys: [{ key: 'c', mod: true }], legendKeys: 'Ctrl+C', legend: 'copy the event' },
  { command: 'paste', keys: [{ key: 'v', mod: true }], legendKeys: 'Ctrl+V', legend: 'paste it at the playhead', joinPrevious: true },
  // Frame steps (1/60 s; Shift: 10): arg 0 back, 1 on, 2 ten back, 3 ten on. A focused marker
  // takes the arrows itself (a nudge), and a ride's sticks take them on a ride.
  {
    command: 'frame', keys: [{ key: 'arrowleft', shift: false }, { key: 'arrowright', shift: false }, { key: 'arrowleft', shift: true }, { key: 'arrowright', shift: true }],
    legendKeys: '←→', legend: 'a frame back / on (Shift: 10; a focused marker: nudge it)',
  },
  { command: 'shuttle', keys: [{ key: 'j' }, { key: 'k' }, { key: 'l' }], legendKeys: 'J / K / L', legend: 'play back / pause / play on (again: faster)' },
  { command: 'loop', keys: [{ key: '[' }, { key: ']' }, { key: '\\' }], legendKeys: '[ / ] / \\', legend: 'loop start / end at the playhead / no loop' },
  { command: 'optimize', keys: [{ key: 'o' }], legendKeys: 'O', legend: 'optimize' },
  { command: 'checkpoint', keys: [{ key: 'c' }], legendKeys: 'C', legend: 'checkpoint: back 3 s and play (ride on from there)' },
  { command: 'view', keys: [{ key: 'v' }], legendKeys: 'V', legend: 'camera: default, side, front, top' },
  { command: 'follow', keys: [{ key: 'f' }], legendKeys: 'F', legend: 'camera follows or stays', joinPrevious: true },
  { command: 'gallery', keys: [{ key: 'g' }], legendKeys: 'G', legend: 'gallery' },
  { command: 'help', keys: [{ key: '?' }], legendKeys: '?', legend: 'help: these keys and a 30-second tour' },
  { command: 'escape', keys: [{ key: 'escape' }], legendKeys: 'Esc', legend: 'deselect / cancel / close', anywhere: true },
];

/** A gamepad ride's table: its sticks and buttons have the arrows and J, K, L (input/rideControls.ts). */
export const RIDE_SHORTCUTS: readonly Shortcut[] = SHORTCUTS.filter((s) => s.command !== 'frame' && s.command !== 'shuttle');

/** The part of a KeyboardEvent the table reads. */
export interface KeyInput {
  key: string;
  code?: string;
  ctrlKey: boolean;
  metaKey: boolean;
  altKey: boolean;
  shiftKey: boolean;
  target?: EventTarget | { tagName?: string; type?: string; matches?(selector: string): boolean; getAttribute?(name: string): string | null } | null;
  preventDefault(): void;
}

export interface Hit {
  command: Command;
  /** Which of the row's keys (the speed keys: 0 for 1x ... 3 for 0.1x). */
  arg: number;
  shortcut: Shortcut;
}

/** A text field, a list or a text area has the focus: it keeps its keys. */
export function isTextEntry(target: KeyInput['target']): boolean {
  const t = target as { tagName?: string; type?: string } | null | undefined;
  if (!t?.tagName) return false;
  const tag = t.tagName.toUpperCase();
  return tag === 'SELECT' || tag === 'TEXTAREA' ||
    (tag === 'INPUT' && !['checkbox', 'radio', 'button', 'file', 'range'].includes(t.type ?? 'text'));
}

/** Whether the focused element got its focus from the keyboard (or a script), not from the pointer. */
export type KeyboardFocus = (target: NonNullable<KeyInput['target']>) => boolean;

const focusVisible: KeyboardFocus = (t) => typeof (t as { matches?: unknown }).matches === 'function' && (t as Element).matches(':focus-visible');

/** A button, checkbox or palette button focused from the keyboard: Space and Enter press it. */
export function isKeyboardFocusedButton(target: KeyInput['target'], keyboardFocus: KeyboardFocus = focusVisible): boolean {
  const t = target as { tagName?: string; type?: string; getAttribute?(name: string): string | null } | null | undefined;
  if (!t?.tagName) return false;
  const tag = t.tagName.toUpperCase();
  const button = tag === 'BUTTON' || (tag === 'INPUT' && ['checkbox', 'radio', 'button'].includes(t.type ?? '')) || t.getAttribute?.('role') === 'button';
  return button && keyboardFocus(t as NonNullable<KeyInput['target']>);
}

function find(ev: KeyInput, chord: boolean, table: readonly Shortcut[]): Hit | null {
  const key = ev.key.toLowerCase();
  for (const shortcut of table) {
    if (!shortcut.command) continue;
    for (let arg = 0; arg < shortcut.keys.length; arg++) {
      const k = shortcut.keys[arg];
      if (!!k.mod !== chord) continue;
      if (k.shift !== undefined && k.shift !== ev.shiftKey) continue;
      if (k.key === key || (k.code !== undefined && k.code === ev.code)) return { command: shortcut.command, arg, shortcut };
    }
  }
  return null;
}

/** The command a key press means here, or null (the key is left to the browser). */
export function commandFor(ev: KeyInput, table: readonly Shortcut[] = SHORTCUTS, keyboardFocus?: KeyboardFocus): Hit | null {
  const typing = isTextEntry(ev.target);
  const mod = ev.ctrlKey || ev.metaKey;
  if (mod && !ev.altKey && !typing) return find(ev, true, table);
  const anywhere = table.filter((s) => s.anywhere);
  const hit = find(ev, false, anywhere);
  if (hit) return hit;
  if (typing || mod || ev.altKey) return null;
  if ((ev.key === ' ' || ev.key === 'Enter') && isKeyboardFocusedButton(ev.target, keyboardFocus)) return null;
  return find(ev, false, table);
}

/** Handles a key press with `run`; true when it was a shortcut. */
export function handleKey(ev: KeyInput, run: (command: Command, arg: number) => void, table: readonly Shortcut[] = SHORTCUTS, keyboardFocus?: KeyboardFocus): boolean {
  const hit = commandFor(ev, table, keyboardFocus);
  if (!hit) return false;
  if (!hit.shortcut.anywhere) ev.preventDefault();
  run(hit.command, hit.arg);
  return true;
}

/** The legend's entries: for each, the keys (text and <kbd> runs) and the words after them. */
export function legendEntries(table: readonly Shortcut[] = SHORTCUTS): { kbd: boolean; text: string }[][] {
  const entries: { kbd: boolean; text: string }[][] = [];
  for (const s of table) {
    const parts: { kbd: boolean; text: string }[] = [];
    // 'Ctrl+Shift+Z / Ctrl+Y' -> Ctrl + Shift + Z / Ctrl + Y, keys as <kbd>; '1–4' and '←→' likewise.
    for (const piece of s.legendKeys.split(/(\+| \/ |–)/)) {
      if (piece === '+' || piece === ' / ' || piece === '–') parts.push({ kbd: false, text: piece });
      else if (piece === '←→') parts.push({ kbd: true, text: '←' }, { kbd: true, text: '→' });
      else if (piece) parts.push({ kbd: true, text: piece });
    }
    ` ${s.legend}`.split(/\{([^}]+)\}/).forEach((text, i) => {
      if (text) parts.push({ kbd: i % 2 === 1, text });
    });
    if (s.joinPrevious && entries.length) entries[entries.length - 1].push({ kbd: false, text: ' · ' }, ...parts);
    else entries.push(parts);
  }
  return entries;
}

/** Writes the legend into `host` (one <span> an entry, keys as <kbd>). */
export function renderLegend(host: HTMLElement, table: readonly Shortcut[] = SHORTCUTS): void {
  host.replaceChildren(...legendEntries(table).map((parts) => {
    const span = document.createElement('span');
    for (const p of parts) {
      if (!p.kbd) span.append(p.text);
      else {
        const k = document.createElement('kbd');
        k.textContent = p.text;
        span.append(k);
      }
    }
    return span;
  }));
}
