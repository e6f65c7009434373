// Persistence on the page: the Save, Open and Share controls, a file dropped on the page, a link
// pasted into the address bar, and the autosave when the page is hidden or closed. The decisions
// (what to open, what a file or link holds, when to save) are Persistence.ts's; this wires them to
// the page's elements.
import type { Motion } from '../model/motion';
import type { PageView } from './PageView';
import { acceptDroppedFiles, type Autosave, downloadMotion, dropFragment, errText, openLink, readMotionFile, shareLink } from './Persistence';
import type { Goal } from '../model/goal';

export interface MotionFilesHost {
  /** The take as a motion (what is saved, shared and autosaved). */
  currentMotion(): Motion;
  /** Opens `motion` in place of the take; `note` is the status line once it is loaded; `goal`, a challenge's. */
  open(motion: Motion, source: string, note: string, goal?: Goal): Promise<void>;
  /** The goal this take's verdict meets, for a challenge link (null: no verdict to challenge with). */
  goalOfTake(): Goal | null;
  showError(message: string): void;
}

export class MotionFiles {
  constructor(
    private readonly host: MotionFilesHost,
    private readonly page: PageView,
    autosave: Autosave,
  ) {
    const el = page.el;
    el.exportTake.addEventListener('click', () => this.save());
    // Open is a button (reachable by Tab and Enter) that opens the file input's dialog.
    el.open.addEventListener('click', () => el.importTake.click());
    el.importTake.addEventListener('change', () => {
      const f = el.importTake.files?.[0];
      if (f) void this.openFile(f);
      el.importTake.value = '';
    });
    acceptDroppedFiles(el.dropOverlay, (f) => void this.openFile(f));
    el.share.addEventListener('click', () => this.share());
    el.shareCopy.addEventListener('click', () => void this.copyLink());
    el.shareChallenge.addEventListener('change', () => this.fillLink());
    document.addEventListener('pointerdown', (ev) => {
      const t = ev.target as Node;
      if (!el.sharePanel.hidden && !el.sharePanel.contains(t) && !el.share.contains(t)) page.showShare(false);
    });
    window.addEventListener('hashchange', () => {
      if (location.hash.includes('motion=')) this.openLink(location.href);
    });
    window.addEventListener('pagehide', () => autosave.flush());
    document.addEventListener('visibilitychange', () => {
      if (document.visibilityState === 'hidden') autosave.flush();
    });
  }

  save(): void {
    const motion = this.host.currentMotion();
    const file = downloadMotion(motion);
    this.page.say(`Saved “${motion.name}” as ${file}.`);
  }

  async openFile(file: File): Promise<void> {
    try {
      const motion = await readMotionFile(file.name, file.size, () => file.text());
      await this.host.open(motion, file.name, `Opened “${motion.name}” from ${file.name}.`);
    } catch (err) {
      this.host.showError(`Could not open ${file.name}: ${errText(err)}. Your motion is unchanged.`);
    }
  }

  openLink(href: string): void {
    let opened;
    try {
      opened = openLink(href);
    } catch (err) {
      return this.host.showError(`Could not open that link: ${errText(err)}. Your motion is unchanged.`);
    }
    if (!opened) return;
    dropFragment();
    void this.host.open(opened.motion, 'share link', opened.note, opened.goal);
  }

  /** The link in the Share panel: the motion, and as a challenge the goal this take's verdict meets. */
  private fillLink(): void {
    const el = this.page.el;
    const goal = this.host.goalOfTake();
    el.shareChallenge.disabled = !goal;
    if (!goal) el.shareChallenge.checked = false;
    el.shareLink.value = shareLink(this.host.currentMotion(), location.href, el.shareChallenge.checked && goal ? goal : undefined);
  }

  /** Share: shows the link in its panel and copies it (a second press closes the panel). */
  share(): void {
    const el = this.page.el;
    if (!el.sharePanel.hidden) return this.page.showShare(false);
    this.fillLink();
    this.page.showShare(true);
    el.shareLink.focus();
    el.shareLink.select();
    void this.copyLink();
  }

  private async copyLink(): Promise<void> {
    const el = this.page.el;
    const link = el.shareLink.value;
    try {
      await navigator.clipboard.writeText(link);
      el.shareStatus.textContent = `copied · ${link.length} characters`;
      this.page.say('Share link copied to the clipboard.');
    } catch {
      el.shareStatus.textContent = 'select it and copy (Ctrl+C)';
      this.page.say('The clipboard is not available here: copy the link from the field.');
    }
  }
}
