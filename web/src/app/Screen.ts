// The Display the command modules talk to, on the real page: renders the app's state into the page's
// elements (PageView), the timeline, the palette and the gallery. Holds no state of its own.
import type { HudItem } from '../sports/sport';
import type { EdgeTrack } from '../analysis/edgeTracks';
import type { Splash } from '../analysis/waterSplash';
import type { OverlayTrack } from '../analysis/overlays';
import type { SceneView } from '../render/SceneView';
import { sportOf } from '../sports';
import type { Gallery } from '../ui/Gallery';
import type { Palette } from '../ui/Palette';
import type { Timeline } from '../ui/Timeline';
import type { AppState, Display } from './AppState';
import type { PageView } from './PageView';

export class Screen implements Display {
  constructor(
    private readonly state: AppState,
    private readonly page: PageView,
    private readonly timeline: Timeline,
    private readonly palette: Palette,
    private readonly gallery: Gallery,
    private readonly view: () => SceneView | null,
  ) {}

  say(text: string): void {
    this.page.say(text);
  }

  showError(message: string, fatal: boolean): void {
    this.page.showError(message, fatal);
    this.updateButtons();
  }

  hideError(): void {
    this.page.hideError();
  }

  showEvents(): void {
    const s = this.state;
    const events = s.events;
    this.timeline.setEvents(events, s.selected, s.armed);
    this.palette.select(events[s.selected], s.armed);
    this.showEventDetail();
    this.page.showEventCount(events.length);
  }

  showSelection(): void {
    const s = this.state;
    this.timeline.setSelected(s.selected, s.armed);
    this.palette.select(s.events[s.selected], s.armed);
    this.showEventDetail();
  }

  showTakeState(): void {
    const s = this.state;
    this.page.showTakeState(s.takeHash, s.verdict, s.bundle ? sportOf(s.bundle) : undefined, !!s.modes.retime, s.events.length, s.runSeen);
    this.page.showChallenge(s.goal, s.bundle ? sportOf(s.bundle) : undefined, s.verdict, s.runSeen);
  }

  showMetrics(): void {
    this.page.showMetrics(this.state.metrics, !!this.state.bundle?.scene.water);
  }

  showRetimeStatus(): void {
    this.page.showRetimeStatus(this.state.modes.retime, (e) => this.state.label(e));
  }

  updateButtons(): void {
    const s = this.state;
    const can = s.usable;
    this.page.showButtons({
      can, ready: s.ready, playing: s.playing, finished: s.finished, retiming: !!s.modes.retime,
      optimizing: s.modes.optimizing, selected: s.selected, eventCount: s.events.length,
      undoDepth: s.edits.undoDepth, redoDepth: s.edits.redoDepth, undoLabel: s.edits.undoLabel, redoLabel: s.edits.redoLabel,
      ghostShown: s.ghostSteps > 0 && this.page.ghostOn && !!this.view(),
    });
    this.palette.setEnabled(can);
    this.timeline.setEnabled(can);
  }

  showSpeed(s: number): void {
    this.page.showSpeed(s);
  }

  showTakeName(name: string): void {
    this.page.showTakeName(name);
  }

  markPreset(index: number): void {
    this.gallery.mark(index);
  }

  showMotionChoice(choice: string): void {
    this.page.el.motions.value = choice;
  }

  setDuration(seconds: number, dt: number): void {
    this.timeline.setDuration(seconds, dt);
  }

  setTakeEnd(seconds: number): void {
    this.timeline.setTakeEnd(seconds);
  }

  showStabilizer(force: readonly number[] | null): void {
    this.view()?.setForce(force);
  }

  showHud(items: readonly HudItem[]): void {
    this.page.showHud(items);
  }

  showLoop(): void {
    const l = this.state.loop;
    this.timeline.setLoop(l && l.from * this.state.dt, l && l.to * this.state.dt);
  }

  showControls(): void {
    const s = this.state;
    this.timeline.setControls(s.controls, s.bundle?.palette.channels ?? []);
  }

  /** Called with each take's marks: whether that take is finished (the physics probe follows takes). */
  onMarks: ((complete: boolean) => void) | null = null;

  showMarks(tracks: EdgeTrack[], splash: Splash | null, overlay: OverlayTrack | null, complete: boolean): void {
    this.onMarks?.(complete);
    this.view()?.setTracks(tracks);
    this.view()?.setSplash(splash);
    this.view()?.setOverlayTrack(overlay);
  }

  clearCurve(): void {
    this.timeline.setCurve(null);
  }

  private showEventDetail(): void {
    const s = this.state;
    const e = s.events[s.selected];
    this.page.showEventDetail(e, e && s.bundle?.palette.action(e.action), s.armed, !!s.modes.retime, s.events.length);
  }
}
