// Retime mode's commands (paper section 3.2): T starts a run (the take replays from t = 0 with
// only its t = 0 events), each Space gives the next event the time of the frame on screen, and the
// run's result becomes one undoable edit when the replay ends or every event is placed; Esc (or
// undo, or T again) cancels and keeps the old times. The run's own bookkeeping is RetimeRun's.
// DOM-free (tests/appCommands.test.ts).
import { type AppState, type Display, type SimPort, showEvents } from './AppState';
import type { EditCommands } from './EditCommands';
import { RetimeRun, type RetimePress } from './RetimeRun';
import type { MotionEvent } from '../model/motion';
import type { Transport } from './Transport';

export interface RetimeHost {
  /** Take time (s) on screen: at `atMs` (a key event's timeStamp, performance.now() time), else now. */
  playhead(atMs?: number): number;
  /** Stops a running timing optimization (it ends when its workers stop). */
  cancelOptimize(): void;
}

export class RetimeCommands {
  constructor(
    private readonly state: AppState,
    private readonly display: Display,
    private readonly sim: SimPort,
    private readonly transport: Transport,
    private readonly editing: EditCommands,
    private readonly host: RetimeHost,
  ) {}

  /** T: starts a run, or cancels the one running. */
  toggle(): void {
    const s = this.state;
    const d = this.display;
    if (s.modes.retime) return this.cancel();
    if (!s.usable || !s.modes.can('retime')) return;
    const run = RetimeRun.start(s.events, s.dt);
    if (!run) return d.say('Nothing to retime: record some events after t = 0 first.');
    s.modes.startRetime(run);
    d.clearCurve();
    s.takeHash = null;
    s.verdict = null;
    d.showTakeState();
    this.sim.retime(run.startEvents);
    s.edits.bump();
    s.finished = false;
    s.playing = true;
    showEvents(s, d, -1, false);
    d.showRetimeStatus();
    d.updateButtons();
  }

  /** Space during a run: the next event happens at the take time on screen at `atMs` (the key's
   *  own instant), so two presses between drawn frames get two times. */
  next(atMs?: number): void {
    const s = this.state;
    const run = s.modes.retime;
    if (!run) return;
    const p = run.press(Math.round(this.host.playhead(atMs) / s.dt));
    if (!s.playing) {
      s.playing = true;
      this.display.updateButtons();
    }
    if (p) this.send(p);
    this.display.showRetimeStatus();
  }

  /** The worker placed a press: the timeline shows it, the next queued press goes out, or the run ends. */
  pressed(events: readonly MotionEvent[]): void {
    const s = this.state;
    const run = s.modes.retime;
    if (!run) return;
    const next = run.pressed(events);
    showEvents(s, this.display, -1, false);
    if (next) this.send(next);
    if (run.complete && !next) this.end();
    else this.display.showRetimeStatus();
  }

  private send(p: RetimePress): void {
    this.sim.press(p.event.action, p.event.x, p.event.y, true, this.state.edits.revision, p.step);
  }

  /** The replay ended or every event was placed: the retimed events become one edit. */
  end(): void {
    const run = this.state.modes.retime;
    if (!run || !run.end()) return;
    this.state.modes.finish('retime');
    const { events, done, rest } = run.result();
    this.editing.edit(events, 'retime the events');
    this.display.showRetimeStatus();
    this.display.say(rest
      ? `Retimed ${done} of ${run.queue.length} events; the run ended before the other ${rest} (kept after the last one). Undo (Ctrl+Z) restores the old timing.`
      : `Retimed all ${done} events. Undo (Ctrl+Z) restores the old timing.`);
  }

  /** Cancels the run: the worker gets the take's events back, with their old times. */
  cancel(): void {
    const s = this.state;
    if (!s.modes.finish('retime')) return;
    s.playing = false;
    this.editing.apply(s.edits.bump(), { select: -1, armed: false });
    this.transport.seek(0);
    this.display.showRetimeStatus();
    this.display.say('Retiming cancelled: the events keep their old times.');
    this.display.updateButtons();
  }

  /** A load or a clear ends any mode: a retiming run at once, an optimization when its workers stop. */
  cancelModes(): void {
    if (this.state.modes.finish('retime')) this.display.showRetimeStatus();
    if (this.state.modes.optimizing) this.host.cancelOptimize();
  }
}
