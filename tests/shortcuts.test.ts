// The key table: a shortcut fires its command, text fields keep their keys, and the legend is the
// table's own reading (so it cannot list a key that does nothing).
import { describe, expect, it } from 'vitest';
import { commandFor, handleKey, legendEntries, RIDE_SHORTCUTS, SHORTCUTS, type Command, type KeyInput } from '../web/src/app/Shortcuts';

function key(k: string, opts: Partial<KeyInput> & { tag?: string; type?: string } = {}): KeyInput & { prevented: boolean } {
  const { tag, type, ...rest } = opts;
  const ev = {
    key: k, code: k === ' ' ? 'Space' : undefined, ctrlKey: false, metaKey: false, altKey: false, shiftKey: false,
    target: tag ? { tagName: tag, type } : null, prevented: false,
    preventDefault() { ev.prevented = true; },
    ...rest,
  };
  return ev;
}

function fire(ev: KeyInput): [Command, number][] {
  const ran: [Command, number][] = [];
  handleKey(ev, (c, a) => ran.push([c, a]));
  return ran;
}

describe('shortcuts', () => {
  it('each key fires its command, and the browser does not also act on it', () => {
    const cases: [KeyInput & { prevented: boolean }, Command, number][] = [
      [key(' '), 'play', 0], [key('r'), 'reset', 0], [key('R', { shiftKey: true }), 'reset', 0], [key('Home'), 'reset', 1], [key('End'), 'end', 0], [key('t'), 'retime', 0],
      [key('ArrowLeft'), 'frame', 0], [key('ArrowRight'), 'frame', 1], [key('ArrowLeft', { shiftKey: true }), 'frame', 2], [key('ArrowRight', { shiftKey: true }), 'frame', 3],
      [key('j'), 'shuttle', 0], [key('k'), 'shuttle', 1], [key('l'), 'shuttle', 2],
      [key('['), 'loop', 0], [key(']'), 'loop', 1], [key('\\'), 'loop', 2],
      [key('o'), 'optimize', 0], [key('g'), 'gallery', 0], [key('Delete'), 'delete', 0], [key('Backspace'), 'delete', 1],
      [key('1'), 'speed', 0], [key('3'), 'speed', 2], [key('4'), 'speed', 3],
      [key('z', { ctrlKey: true }), 'undo', 0], [key('z', { metaKey: true }), 'undo', 0],
      [key('Z', { ctrlKey: true, shiftKey: true }), 'redo', 0], [key('y', { ctrlKey: true }), 'redo', 1],
    ];
    for (const [ev, command, arg] of cases) {
      expect(fire(ev), `${ev.key}`).toEqual([[command, arg]]);
      expect(ev.prevented, `${ev.key} prevented`).toBe(true);
    }
  });

  it('Space is not taken from a focused text field, list or text area; Esc still works there', () => {
    for (const [tag, type] of [['INPUT', 'text'], ['INPUT', 'number'], ['INPUT', undefined], ['SELECT', undefined], ['TEXTAREA', undefined]]) {
      const ev = key(' ', { tag, type });
      expect(fire(ev), `${tag} ${type}`).toEqual([]);
      expect(ev.prevented).toBe(false);
      expect(fire(key('z', { tag, type, ctrlKey: true }))).toEqual([]); // the field's own undo
    }
    const esc = key('Escape', { tag: 'INPUT', type: 'text' });
    expect(fire(esc)).toEqual([['escape', 0]]);
    expect(esc.prevented).toBe(false); // the field may close its own popup too
  });

  it('a button the pointer clicked does not keep Space: after clicking Retime, Space places the next event', () => {
    const clicked = (tag: string, type?: string, role?: string) => ({ tagName: tag, type, matches: () => false, getAttribute: (n: string) => (n === 'role' ? role ?? null : null) });
    expect(fire(key(' ', { target: clicked('BUTTON') }))).toEqual([['play', 0]]);
    expect(fire(key(' ', { target: clicked('INPUT', 'checkbox') }))).toEqual([['play', 0]]);
    expect(fire(key(' ', { tag: 'BUTTON' }))).toEqual([['play', 0]]);
  });

  it('a button the keyboard focused keeps Space and Enter, which press it; other keys still work there', () => {
    const tabbed = (tag: string, type?: string, role?: string) => ({ tagName: tag, type, matches: (s: string) => s === ':focus-visible', getAttribute: (n: string) => (n === 'role' ? role ?? null : null) });
    for (const target of [tabbed('BUTTON'), tabbed('INPUT', 'checkbox'), tabbed('g', undefined, 'button')]) {
      const space = key(' ', { target });
      expect(fire(space)).toEqual([]);
      expect(space.prevented).toBe(false);
      expect(fire(key('Enter', { target }))).toEqual([]);
      expect(fire(key('j', { target }))).toEqual([['shuttle', 0]]);
    }
    // Not a button: a focused timeline or view keeps nothing.
    expect(fire(key(' ', { target: tabbed('DIV') }))).toEqual([['play', 0]]);
  });

  it('keys with another modifier, or chords that are not shortcuts, are left to the browser', () => {
    for (const ev of [key('r', { ctrlKey: true }), key('r', { altKey: true }), key(' ', { metaKey: true }), key('z', { ctrlKey: true, altKey: true }), key('Escape', { ctrlKey: true }), key('5'), key('x')]) {
      expect(fire(ev), `${ev.key}`).toEqual([]);
      expect(ev.prevented).toBe(false);
    }
    expect(commandFor(key('Escape', { ctrlKey: true, altKey: true }))?.command).toBe('escape');
  });

  it('on a ride the arrows and J, K, L are the ride\'s: the table leaves them alone', () => {
    for (const k of ['ArrowLeft', 'ArrowRight', 'j', 'k', 'l']) expect(commandFor(key(k), RIDE_SHORTCUTS), k).toBeNull();
    expect(commandFor(key(' '), RIDE_SHORTCUTS)?.command).toBe('play');
    expect(commandFor(key('c'), RIDE_SHORTCUTS)?.command).toBe('checkpoint');
  });

  it('the legend lists every key the table handles, with its words', () => {
    const text = legendEntries().map((parts) => parts.map((p) => p.text).join(''));
    expect(text).toContain('Space play / pause');
    expect(text).toContain('Ctrl+Z undo · Ctrl+Shift+Z / Ctrl+Y redo');
    expect(text).toContain('1–4 speed 1 · ½ · ¼ · 1/10');
    expect(text).toContain('T retime (then Space per event)');
    for (const s of SHORTCUTS) expect(text.some((t) => t.includes(s.legend.replace(/[{}]/g, '')))).toBe(true);
    const kbds = legendEntries().flat().filter((p) => p.kbd).map((p) => p.text);
    expect(kbds).toEqual(expect.arrayContaining(['Space', 'R', 'T', '1', '4', 'Ctrl', 'Shift', 'Z', 'Y', 'Del', '←', '→', 'O', 'G', 'Esc', 'Home', 'End']));
    expect(text).toContain('R / Home reset · End the end of the run');
  });
});
