// Persistence of the motion: the autosave comes back after a reload, a share link in the address
// wins over it, broken storage or files are reported and refused, and saved files get tidy names.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { motionToLink } from '../web/src/model/link';
import { MAX_MOTION_BYTES, serializeMotion, type Motion } from '../web/src/model/motion';
import { Autosave, AUTOSAVE_DELAY_MS, AUTOSAVE_KEY, motionFileName, openLink, readMotionFile, startMotion, type KeyValueStore } from '../web/src/app/Persistence';

const MOTION: Motion = {
  scene: 'platform-5m', name: 'my dive',
  events: [{ t: 0, action: 'stand-forward', x: 0.5, y: 0.1 }, { t: 0.45, action: 'crouch-forward', x: 0.5, y: 0.5 }],
};

class MemoryStore implements KeyValueStore {
  readonly map = new Map<string, string>();
  getItem(k: string) { return this.map.get(k) ?? null; }
  setItem(k: string, v: string) { this.map.set(k, v); }
}

afterEach(() => {
  vi.useRealTimers();
});

describe('autosave', () => {
  it('an autosaved motion comes back (after the quiet delay, not before)', () => {
    vi.useFakeTimers();
    const store = new MemoryStore();
    const save = new Autosave(() => store, () => MOTION, AUTOSAVE_DELAY_MS, () => 1234);
    save.schedule();
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS - 1);
    expect(store.map.has(AUTOSAVE_KEY)).toBe(false);
    vi.advanceTimersByTime(1);
    // A reload: a new page reads the same storage.
    const restored = new Autosave(() => store, () => null).read();
    expect(restored).toEqual({ motion: { ...MOTION, duration: undefined }, savedAt: 1234 });
  });

  it('a burst of edits is saved once, with the last motion', () => {
    vi.useFakeTimers();
    const store = new MemoryStore();
    const writes = vi.spyOn(store, 'setItem');
    let current = MOTION;
    const save = new Autosave(() => store, () => current);
    for (let k = 0; k < 5; k++) {
      current = { ...MOTION, name: `edit ${k}` };
      save.schedule();
      vi.advanceTimersByTime(100);
    }
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(writes).toHaveBeenCalledTimes(1);
    expect(save.read()!.motion.name).toBe('edit 4');
  });

  it('flush saves at once; nothing is saved while there is no motion (still loading)', () => {
    const store = new MemoryStore();
    new Autosave(() => store, () => null).flush();
    expect(store.map.size).toBe(0);
    new Autosave(() => store, () => MOTION).flush();
    expect(JSON.parse(store.map.get(AUTOSAVE_KEY)!).motion).toBe(serializeMotion(MOTION));
  });

  it('disabled or full storage is no error; a damaged saved motion is reported', () => {
    const broken = () => { throw new Error('SecurityError'); };
    const off = new Autosave(broken, () => MOTION);
    expect(() => off.flush()).not.toThrow();
    expect(off.read()).toBeNull();
    const full: KeyValueStore = { getItem: () => null, setItem: () => { throw new Error('QuotaExceededError'); } };
    expect(() => new Autosave(() => full, () => MOTION).flush()).not.toThrow();
    const store = new MemoryStore();
    store.setItem(AUTOSAVE_KEY, JSON.stringify({ savedAt: 1, motion: '{"format":"airtime-motion","version":1}' }));
    const start = startMotion('http://x/', new Autosave(() => store, () => null));
    expect(start.motion).toBeUndefined();
    expect(start.errors).toHaveLength(1);
    expect(start.errors[0]).toContain('could not be restored');
  });
});

describe('what opens at start', () => {
  it('a share link in the address wins over the autosave', () => {
    const store = new MemoryStore();
    new Autosave(() => store, () => MOTION).flush();
    const other = { ...MOTION, name: 'from a link', events: MOTION.events.slice(0, 1) };
    const start = startMotion(motionToLink(other, 'http://x/'), new Autosave(() => store, () => null));
    expect(start.motion?.name).toBe('from a link');
    expect(start.fromLink).toBe(true);
    expect(start.source).toBe('share link');
    expect(start.errors).toEqual([]);
  });

  it('without a link the saved motion is restored, and the note says so', () => {
    const store = new MemoryStore();
    new Autosave(() => store, () => MOTION).flush();
    const start = startMotion('http://x/#other=1', new Autosave(() => store, () => null));
    expect(start.motion?.events).toEqual(MOTION.events);
    expect(start.fromLink).toBe(false);
    expect(start.note).toMatch(/^Restored “my dive” \(2 events\) from this browser/);
  });

  it('a broken link is reported and the saved motion opens instead', () => {
    const store = new MemoryStore();
    new Autosave(() => store, () => MOTION).flush();
    const start = startMotion('http://x/#motion=AAAA!!', new Autosave(() => store, () => null));
    expect(start.errors[0]).toContain('Could not open the link in the address bar');
    expect(start.motion?.name).toBe('my dive');
    expect(start.fromLink).toBe(false);
  });

  it('a link navigated to opens; one without a motion is ignored', () => {
    expect(openLink(motionToLink(MOTION, 'http://x/'))!.note).toBe('Opened “my dive” from the share link.');
    expect(openLink('http://x/#nothing=here')).toBeUndefined();
    expect(() => openLink('http://x/#motion=')).toThrow(/no motion data/);
  });
});

describe('files', () => {
  it('a saved file opens to the same motion; a broken or huge one is refused by name', async () => {
    const text = serializeMotion(MOTION);
    expect((await readMotionFile('a.json', text.length, async () => text)).events).toEqual(MOTION.events);
    const bad = JSON.parse(text);
    bad.events[1].x = 7;
    await expect(readMotionFile('broken.json', 100, async () => JSON.stringify(bad))).rejects.toThrow(/broken\.json.*events\[1\]\.x/);
    let read = false;
    await expect(readMotionFile('huge.json', MAX_MOTION_BYTES + 1, async () => { read = true; return text; })).rejects.toThrow(/huge\.json.*KiB/);
    expect(read).toBe(false); // never read into memory
  });

  it('the file name comes from the take name', () => {
    expect(motionFileName('My Dive: 105B!')).toBe('my-dive-105b.json');
    expect(motionFileName('  ')).toBe('take.json');
  });
});
