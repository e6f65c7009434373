// The preset gallery: the index's presets listed by their codes with names and degree of
// difficulty, each read by its scene's sport module (sport.readCode). Choosing one loads and plays
// it. Built with createElement/textContent only.
import type { GalleryReading } from '../sports/sport';

export interface GalleryEntry {
  /** Index into the model index's motion list. */
  index: number;
  file: string;
  code?: string;
  name: string;
  scene: string;
  /** The scene's name, shown beside the group when a sport's presets come from several scenes. */
  sceneName?: string;
}

export interface GalleryItem extends GalleryEntry {
  title: string;
  dd?: number;
  group: string;
}

/** Reads a preset's code through its sport; undefined for no code or one its sport does not know. */
export type CodeReader = (entry: GalleryEntry) => GalleryReading | undefined;

export function galleryItems(entries: GalleryEntry[], read: CodeReader): GalleryItem[] {
  const readings = entries.map((e) => ({ e, r: read(e) }));
  // A sport (the sort key's first character) with presets in several scenes: its groups are per
  // scene, in the index's scene order ("2 flips · Summer site" after "2 flips · Winter site").
  const scenesOf = new Map<string, string[]>();
  for (const { e, r } of readings) {
    if (!r) continue;
    const list = scenesOf.get(r.sortKey[0]) ?? [];
    if (!list.includes(e.scene)) list.push(e.scene);
    scenesOf.set(r.sortKey[0], list);
  }
  return readings
    .map(({ e, r }) => {
      if (!r) return { item: { ...e, title: e.name, group: 'other' }, key: '~' + e.name };
      const scenes = scenesOf.get(r.sortKey[0])!;
      const split = scenes.length > 1;
      const group = split ? `${r.group} · ${e.sceneName ?? e.scene}` : r.group;
      const key = split ? `${r.sortKey[0]}${String(scenes.indexOf(e.scene)).padStart(2, '0')}${r.sortKey}` : r.sortKey;
      return { item: { ...e, code: r.code, title: r.title, dd: r.dd, group }, key };
    })
    .sort((a, b) => (a.key < b.key ? -1 : a.key > b.key ? 1 : 0))
    .map(({ item }) => item);
}

export class Gallery {
  private list: HTMLElement;
  private count: HTMLElement;
  private current = -1;

  constructor(
    readonly root: HTMLElement,
    private readonly onChoose: (index: number) => void,
    private readonly onClose: () => void,
  ) {
    root.replaceChildren();
    const head = document.createElement('header');
    head.className = 'gallery-head';
    const h = document.createElement('h2');
    h.textContent = 'Preset gallery';
    this.count = document.createElement('span');
    this.count.className = 'gallery-count';
    const close = document.createElement('button');
    close.className = 'btn btn-small btn-quiet';
    close.textContent = '✕';
    close.setAttribute('aria-label', 'Close the gallery');
    close.addEventListener('click', () => this.onClose());
    head.append(h, this.count, close);
    const note = document.createElement('p');
    note.className = 'gallery-note';
    note.textContent = 'The paper’s motions, by sport. Choose one to load and play it; then edit it like any take.';
    this.list = document.createElement('ol');
    this.list.className = 'gallery-list';
    root.append(head, note, this.list);
  }

  build(entries: GalleryEntry[], read: CodeReader): void {
    this.list.replaceChildren();
    const items = galleryItems(entries, read);
    this.count.textContent = `${items.length} preset${items.length === 1 ? '' : 's'}`;
    let lastGroup = '';
    for (const it of items) {
      if (it.group !== lastGroup && it.group !== 'other') {
        lastGroup = it.group;
        const g = document.createElement('li');
        g.className = 'gallery-group';
        g.textContent = it.group;
        this.list.appendChild(g);
      }
      const li = document.createElement('li');
      const b = document.createElement('button');
      b.className = 'gallery-item';
      b.dataset.index = String(it.index);
      b.dataset.code = it.code ?? '';
      b.dataset.scene = it.scene;
      if (it.dd !== undefined) b.dataset.dd = String(it.dd);
      const code = document.createElement('span');
      code.className = 'gallery-code mono';
      code.textContent = it.code ?? '—';
      const name = document.createElement('span');
      name.className = 'gallery-name';
      name.textContent = it.title;
      const dd = document.createElement('span');
      dd.className = 'gallery-dd mono';
      // One decimal where the table has one (1.3), two where it has two (2.05).
      dd.textContent = it.dd !== undefined ? `DD ${it.dd.toFixed(Number.isInteger(Math.round(it.dd * 100) / 10) ? 1 : 2)}` : '';
      b.append(code, name, dd);
      b.title = `${it.name} (${it.file})`;
      b.addEventListener('click', () => this.onChoose(it.index));
      li.appendChild(b);
      this.list.appendChild(li);
    }
    this.mark(this.current);
  }

  /** Highlights the preset on screen (-1: none). */
  mark(index: number): void {
    this.current = index;
    for (const b of this.list.querySelectorAll<HTMLButtonElement>('.gallery-item')) {
      const on = Number(b.dataset.index) === index;
      b.classList.toggle('current', on);
      b.setAttribute('aria-current', on ? 'true' : 'false');
    }
  }

  focusFirst(): void {
    (this.list.querySelector<HTMLButtonElement>('.gallery-item.current') ?? this.list.querySelector<HTMLButtonElement>('.gallery-item'))?.focus();
  }
}
