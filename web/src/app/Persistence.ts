// Persistence of the motion: files (save, open, drop on the page), share links (the whole motion in
// the URL fragment) and the autosave to the browser's local storage, restored after a reload.
// What to open at start: a share link in the address wins, then the motion saved in this browser.
// The logic takes its storage, clock and address as arguments, so it is tested in Node
// (tests/persistence.test.ts); the few browser-only steps (download, drop, history) are at the end.
import { ModelError } from '../model/check';
import { motionFromLink, motionToLink } from '../model/link';
import { MAX_MOTION_BYTES, parseMotion, serializeMotion, type Motion } from '../model/motion';
import { goalFromLink, type Goal } from '../model/goal';

export const AUTOSAVE_KEY = 'airtime.autosave.v1';
/** Edits come in bursts (a drag, a retiming run): the save waits for a quiet moment. */
export const AUTOSAVE_DELAY_MS = 400;
const SAVED_SOURCE = 'the motion saved in this browser';

/** The part of the Web Storage API the autosave uses. */
export interface KeyValueStore {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

export interface Restored {
  motion: Motion;
  savedAt?: number;
}

export const errText = (err: unknown): string => (err instanceof Error ? err.message : String(err));

export class Autosave {
  private timer: ReturnType<typeof setTimeout> | undefined;

  /**
   * @param store the storage (a function: reading `localStorage` itself throws where storage is disabled)
   * @param current the motion to save, or null when there is none to save (still loading)
   */
  constructor(
    private readonly store: () => KeyValueStore,
    private readonly current: () => Motion | null,
    readonly delayMs = AUTOSAVE_DELAY_MS,
    private readonly now: () => number = Date.now,
  ) {}

  /** Saves after `delayMs` without a newer call. */
  schedule(): void {
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.flush(), this.delayMs);
  }

  /** Saves now (the page is being hidden or closed). */
  flush(): void {
    clearTimeout(this.timer);
    const motion = this.current();
    if (!motion) return;
    try {
      this.store().setItem(AUTOSAVE_KEY, JSON.stringify({ savedAt: this.now(), motion: serializeMotion(motion) }));
    } catch {
      /* storage full or disabled: nothing to do but carry on */
    }
  }

  /** The saved motion; null when there is none (or no storage); an Error when it cannot be read. */
  read(): Restored | null {
    let raw: string | null;
    try {
      raw = this.store().getItem(AUTOSAVE_KEY);
    } catch {
      return null;
    }
    if (!raw) return null;
    const doc = JSON.parse(raw) as { savedAt?: unknown; motion?: unknown };
    if (typeof doc.motion !== 'string') throw new Error('no motion in it');
    const motion = parseMotion(SAVED_SOURCE, doc.motion);
    return { motion, savedAt: typeof doc.savedAt === 'number' ? doc.savedAt : undefined };
  }
}

export interface StartMotion {
  motion?: Motion;
  source?: string;
  /** What the status line says once it is loaded. */
  note?: string;
  /** The address carried the motion: it should now be dropped from it. */
  fromLink: boolean;
  /** A challenge link's goal (checked by the page against its own judging of the take). */
  goal?: Goal;
  /** Problems to show (the page then starts with what it could open). */
  errors: string[];
}

/** What to open at start: the share link in `href` wins, then the autosaved motion. */
export function startMotion(href: string, autosave: Autosave): StartMotion {
  const out: StartMotion = { fromLink: false, errors: [] };
  if (href.includes('#') && href.slice(href.indexOf('#')).includes('motion=')) {
    try {
      const motion = motionFromLink(href);
      out.note = `Opened “${motion!.name}” from the share link.`;
      out.motion = motion;
      out.source = 'share link';
      out.fromLink = true;
      out.goal = goalFromLink(href);
      if (out.goal) out.note = `Opened the challenge “${motion!.name}” from the link.`;
    } catch (err) {
      out.errors.push(`Could not open the link in the address bar: ${errText(err)}`);
    }
  }
  if (!out.motion) {
    try {
      const saved = autosave.read();
      if (saved) {
        const n = saved.motion.events.length;
        out.motion = saved.motion;
        out.source = SAVED_SOURCE;
        out.note = `Restored “${saved.motion.name}” (${n} event${n === 1 ? '' : 's'}) from this browser${saved.savedAt ? `, saved ${new Date(saved.savedAt).toLocaleString()}` : ''}.`;
      }
    } catch (err) {
      out.errors.push(`The motion saved in this browser could not be restored (${errText(err)}); starting with an empty take.`);
    }
  }
  return out;
}

/** A motion opened from a link pasted or navigated to; undefined when the link carries none. */
export function openLink(href: string): { motion: Motion; note: string; goal?: Goal } | undefined {
  const motion = motionFromLink(href);
  const goal = motion && goalFromLink(href);
  if (!motion) return undefined;
  return { motion, goal, note: goal ? `Opened the challenge “${motion.name}” from the link.` : `Opened “${motion.name}” from the share link.` };
}

/** A motion file's contents (opened or dropped); ModelError naming the file when it is not one. */
export function readMotionFile(name: string, size: number, text: () => Promise<string>): Promise<Motion> {
  if (size > MAX_MOTION_BYTES) {
    return Promise.reject(new ModelError(name, '', `the file is ${(size / 1024).toFixed(0)} KiB, larger than ${MAX_MOTION_BYTES / 1024} KiB: not a motion file`));
  }
  return text().then((t) => parseMotion(name, t));
}

/** The file name a take is saved under. */
export function motionFileName(takeName: string): string {
  return `${takeName.replace(/[^a-z0-9]+/gi, '-').replace(/^-|-$/g, '').toLowerCase() || 'take'}.json`;
}

export function shareLink(motion: Motion, href: string, goal?: Goal): string {
  return motionToLink(motion, href, goal);
}

// ------------------------------------------------------------------ browser-only steps

/** Saves `motion` as a download; returns the file name. */
export function downloadMotion(motion: Motion): string {
  return downloadFile(motionFileName(motion.name), serializeMotion(motion), 'application/json');
}

/** Offers `data` as a download named `name`; returns the name. */
export function downloadFile(name: string, data: BlobPart, type: string): string {
  const url = URL.createObjectURL(data instanceof Blob ? data : new Blob([data], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
  return name;
}

/** The motion is now the page's own: the address no longer carries it (a reload keeps edits). */
export function dropFragment(): void {
  try {
    history.replaceState(history.state, '', location.pathname + location.search);
  } catch {
    /* not allowed here: harmless */
  }
}

/** A motion file dropped anywhere on the page goes to `open`; `overlay` shows while one is dragged over. */
export function acceptDroppedFiles(overlay: HTMLElement, open: (file: File) => void): void {
  let dragDepth = 0;
  const hasFiles = (ev: DragEvent) => Array.from(ev.dataTransfer?.types ?? []).includes('Files');
  window.addEventListener('dragenter', (ev) => {
    if (!hasFiles(ev)) return;
    ev.preventDefault();
    dragDepth++;
    overlay.hidden = false;
  });
  window.addEventListener('dragover', (ev) => {
    if (!hasFiles(ev)) return;
    ev.preventDefault();
    if (ev.dataTransfer) ev.dataTransfer.dropEffect = 'copy';
  });
  window.addEventListener('dragleave', () => {
    dragDepth = Math.max(0, dragDepth - 1);
    if (dragDepth === 0) overlay.hidden = true;
  });
  window.addEventListener('drop', (ev) => {
    ev.preventDefault();
    dragDepth = 0;
    overlay.hidden = true;
    const f = ev.dataTransfer?.files?.[0];
    if (f) open(f);
  });
}
