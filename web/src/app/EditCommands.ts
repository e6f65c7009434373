// The edit commands (paper section 3.2): a palette press, dragging a marker, changing the selected
// event's parameters, delete, clear, undo and redo. Each is one entry of the undo history
// (TakeEdits) and has the worker resimulate the take from its nearest saved state. A press while
// playing cuts the take at the playhead and goes on live; a press while paused inserts the event at
// the playhead (the worker computes both: the events come back in a 'take' or 'events' message).
// DOM-free (tests/appCommands.test.ts).
import { clampEventTime, type MotionEvent } from '../model/motion';
import { type AppState, type Display, type SaveScheduler, type SimPort, showEvents } from './AppState';
import { copyEvents } from './TakeEdits';
import type { Transport } from './Transport';

export type EditOpts = { ghost?: boolean; keepCurve?: boolean; select?: number; armed?: boolean };

export interface EditHost {
  /** Take time (s) of the frame on screen. */
  playhead(): number;
  cancelRetime(): void;
  /** Ends a retiming run or an optimization (a clear replaces the events they work on). */
  cancelModes(): void;
}

export class EditCommands {
  constructor(
    private readonly state: AppState,
    private readonly display: Display,
    private readonly sim: SimPort,
    private readonly transport: Transport,
    private readonly autosave: SaveScheduler,
    private readonly host: EditHost,
  ) {}

  /** Makes `events` the take (one undoable edit) and resimulates it. */
  edit(events: MotionEvent[], label: string, opts: EditOpts = {}): void {
    if (!this.state.usable) return;
    const r = this.state.edits.change(events, label);
    this.apply(r.rev, opts);
  }

  /** Shows the take's events and has the worker resimulate them as revision `rev`. */
  apply(rev: number, opts: EditOpts = {}): void {
    const s = this.state;
    const events = s.edits.list;
    if (!opts.keepCurve) this.display.clearCurve();
    this.clearResult();
    const sel = opts.select ?? (s.selected < events.length ? s.selected : -1);
    showEvents(s, this.display, sel, opts.armed ?? (s.armed && sel === s.selected));
    this.sim.setEvents(copyEvents(events), rev, opts.ghost ?? false);
    this.autosave.schedule();
    this.display.updateButtons();
  }

  /** The take changed: its hash, cost and verdict are not known until it is simulated again. */
  clearResult(): void {
    this.state.forgetResult();
    this.display.showTakeState();
  }

  /** A click on a marker (armed) or Esc (none). */
  select(i: number, armed: boolean): void {
    if (this.state.modes.retime) return;
    this.state.setSelection(i, armed);
    this.display.showSelection();
    this.display.updateButtons();
  }

  undo(): void {
    const s = this.state;
    if (!s.usable) return;
    if (s.modes.retime) return this.host.cancelRetime();
    const r = s.edits.undo();
    if (!r) return this.display.say('Nothing to undo.');
    this.apply(r.rev);
    this.display.say(`Undid: ${r.label}.`);
  }

  redo(): void {
    const s = this.state;
    if (!s.usable || s.modes.retime) return;
    const r = s.edits.redo();
    if (!r) return this.display.say('Nothing to redo.');
    this.apply(r.rev);
    this.display.say(`Redid: ${r.label}.`);
  }

  /** A press at (x, y) in `action`'s button; `shift` changes the selected event even when not armed. */
  press(action: string, x: number, y: number, shift: boolean): void {
    const s = this.state;
    const d = this.display;
    if (!s.usable) return;
    if (s.modes.retime) return d.say('Retiming: press Space for the next event (Esc cancels).');
    const sel = s.events[s.selected];
    if ((s.armed || shift) && sel && sel.action === action) {
      // Offline adjustment of the selected event's two parameters.
      const events = copyEvents(s.events);
      events[s.selected] = { ...sel, x, y };
      this.edit(events, `change ${s.label(sel)}’s parameters`, { armed: s.armed });
      return d.say(`Changed ${s.label(sel)} at ${sel.t.toFixed(3)} s to x ${x.toFixed(2)}, y ${y.toFixed(2)}; resimulating.`);
    }
    if (shift) return d.say('Shift+press changes the selected event: first click its marker on the timeline, then press in its button.');
    if (s.finished) return d.say('The playhead is at the end of the take. Press R or drag the playhead back to record an action earlier.');
    const rev = s.edits.request(`record ${s.label({ action, t: 0, x, y })}`);
    d.clearCurve();
    const t = this.host.playhead();
    this.sim.press(action, x, y, s.playing, rev, Math.round(t / s.dt));
    if (!s.playing) {
      s.takeHash = null;
      s.verdict = null;
      d.showTakeState();
      d.say(`Inserted ${s.label({ action, t, x, y })} at ${t.toFixed(3)} s (x ${x.toFixed(2)}, y ${y.toFixed(2)}); resimulating.`);
      s.selected = -1;
    }
  }

  /** A marker dragged (or nudged) to `t` (the timeline snapped it and kept it between its neighbours). */
  move(i: number, t: number): void {
    const s = this.state;
    const e = s.events[i];
    // A failed simulation refuses edits: the marker snaps back and nothing claims it moved.
    if (!e || s.modes.retime || !s.usable) return showEvents(s, this.display, s.selected, s.armed);
    const events = copyEvents(s.events);
    events[i] = { ...e, t };
    this.edit(events, `move ${s.label(e)} to ${t.toFixed(3)} s`, { select: i, armed: true });
    this.display.say(`Moved ${s.label(e)} from ${e.t.toFixed(3)} s to ${t.toFixed(3)} s; resimulating.`);
  }

  /** The selected event's fields typed in (t snapped to the step and kept between its neighbours,
   *  x and y within [0, 1]): one undoable edit. */
  setFields(i: number, fields: { t?: number; x?: number; y?: number }): void {
    const s = this.state;
    const e = s.events[i];
    if (!e || s.modes.retime || !s.usable) return;
    const given = (v: number | undefined): v is number => v !== undefined && Number.isFinite(v);
    const unit = (v: number | undefined, was: number) => (given(v) ? Number(Math.min(1, Math.max(0, v)).toFixed(4)) : was);
    // An event at t = 0 keeps it (a start position or stance is placed there).
    const t = e.t === 0 || !given(fields.t) ? e.t : clampEventTime(s.events, i, fields.t, s.dt, s.durationSteps * s.dt);
    const next = { ...e, t, x: unit(fields.x, e.x), y: unit(fields.y, e.y) };
    if (next.t === e.t && next.x === e.x && next.y === e.y) return showEvents(s, this.display, i, s.armed);
    const events = copyEvents(s.events);
    events[i] = next;
    this.edit(events, `set ${s.label(e)} to t ${next.t.toFixed(3)} s, x ${next.x.toFixed(2)}, y ${next.y.toFixed(2)}`, { select: i, armed: s.armed });
    this.display.say(`${s.label(e)}: t ${next.t.toFixed(3)} s, x ${next.x.toFixed(2)}, y ${next.y.toFixed(2)}; resimulating.`);
  }

  /** Ctrl+C: the selected event to the page's clipboard (its action and parameters). */
  copy(): void {
    const s = this.state;
    const e = s.events[s.selected];
    if (!e) return this.display.say('Select an event on the timeline to copy it.');
    this.clipboard = { ...e };
    this.display.say(`Copied ${s.label(e)} (x ${e.x.toFixed(2)}, y ${e.y.toFixed(2)}): Ctrl+V records it at the playhead.`);
  }

  /** Ctrl+V: the copied event recorded at the playhead, as a press of its button there. */
  paste(): void {
    const c = this.clipboard;
    if (!c) return this.display.say('Nothing copied yet: select an event and press Ctrl+C.');
    if (!this.state.bundle?.palette.action(c.action)) return this.display.say(`This scene's palette has no "${c.action}" button.`);
    this.state.armed = false;
    this.press(c.action, c.x, c.y, false);
  }

  private clipboard: MotionEvent | null = null;

  deleteSelected(): void {
    const s = this.state;
    const e = s.events[s.selected];
    if (!s.usable) return;  // refused after a failure, as every edit is
    if (!e || s.modes.retime) return this.display.say('Select an event on the timeline first, then delete it.');
    const events = copyEvents(s.events);
    events.splice(s.selected, 1);
    this.edit(events, `delete ${s.label(e)}`, { select: -1, armed: false });
    this.display.say(`Deleted ${s.label(e)} at ${e.t.toFixed(3)} s. Undo (Ctrl+Z) brings it back.`);
  }

  /** Removes every event (one undoable edit) and puts the playhead at 0. Refused after a failure. */
  clear(): void {
    const s = this.state;
    if (!s.usable || s.events.length === 0) return;
    this.host.cancelModes();
    s.playing = false;
    s.finished = false; // the playhead goes back to 0: a press right after Clear records there
    this.edit([], 'clear all events', { select: -1, armed: false });
    this.transport.seek(0);
    this.display.say('All events removed (undo brings them back). Press palette buttons while playing or paused to record a new take.');
  }
}
