// The preset gallery: the index's dives listed by FINA number with their names and 5 m degree of
// difficulty (from the code, via parseDiveCode / diveName / degreeOfDifficulty5m). Choosing one
// loads and plays it. Built with createElement/textContent only.
import { degreeOfDifficulty5m, parseDiveCode } from '../judge/difficulty';
import { diveName } from '../judge/diveJudge';

export interface GalleryEntry {
  /** Index into the model index's motion list. */
  index: number;
  file: string;
  code?: string;
  name: string;
}

export interface GalleryItem extends GalleryEntry {
  title: string;
  dd?: number;
  group: string;
}

const GROUPS = ['forward', 'back', 'reverse', 'inward', 'twisting'];

/** Sort key: by group digit then number ("101B" < "105B" < "201A" < "5132D"); no code last. */
function sortKey(code: string | undefined): string {
  return code ? code.toUpperCase().padStart(5, '0') : 'zzzzz';
}

export function galleryItems(entries: GalleryEntry[]): GalleryItem[] {
  return entries
    .map((e): GalleryItem => {
      const parts = e.code ? parseDiveCode(e.code) : undefined;
      if (!parts) return { ...e, title: e.name, group: 'other' };
      return {
        ...e,
        code: e.code!.toUpperCase(),
        title: diveName(parts.group, parts.halfSomersaults, parts.halfTwists, parts.position),
        dd: degreeOfDifficulty5m(parts.group, parts.halfSomersaults, parts.halfTwists, parts.position),
        group: parts.halfTwists > 0 ? 'twisting' : parts.group,
      };
    })
    .sort((a, b) => (sortKey(a.code) < sortKey(b.code) ? -1 : sortKey(a.code) > sortKey(b.code) ? 1 : 0));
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
    h.textContent = 'Dive gallery';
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
    note.textContent = 'The paper’s 5 m platform dives. Choose one to load and play it; then edit it like any take.';
    this.list = document.createElement('ol');
    this.list.className = 'gallery-list';
    root.append(head, note, this.list);
  }

  build(entries: GalleryEntry[]): void {
    this.list.replaceChildren();
    const items = galleryItems(entries);
    this.count.textContent = `${items.length} preset${items.length === 1 ? '' : 's'}`;
    let lastGroup = '';
    for (const it of items) {
      if (it.group !== lastGroup && GROUPS.includes(it.group)) {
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
      if (it.dd !== undefined) b.dataset.dd = String(it.dd);
      const code = document.createElement('span');
      code.className = 'gallery-code mono';
      code.textContent = it.code ?? '—';
      const name = document.createElement('span');
      name.className = 'gallery-name';
      name.textContent = it.title;
      const dd = document.createElement('span');
      dd.className = 'gallery-dd mono';
      dd.textContent = it.dd !== undefined ? `DD ${it.dd.toFixed(1)}` : '';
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
