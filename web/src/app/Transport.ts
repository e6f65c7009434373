// Play, pause, reset, the speed and scrubbing: the playhead moves through the take the worker holds.
// Seeks are paced: one in flight at a time, and while it is out only the latest wanted step is kept,
// so a fast drag on the timeline never queues up a backlog of seeks. DOM-free
// (tests/appCommands.test.ts).
import type { AppState, Display, SimPort } from './AppState';

export interface TransportHost {
  /** Reset during a retiming run cancels it. */
  cancelRetime(): void;
}

export class Transport {
  private seekInFlight = false;
  private seekWanted = -1;
  private wasPlayingBeforeScrub = false;

  constructor(
    private readonly state: AppState,
    private readonly display: Display,
    private readonly sim: Pick<SimPort, 'seek'>,
    private readonly host: TransportHost,
  ) {}

  togglePlay(): void {
    const s = this.state;
    if (!s.usable) return;
    if (s.finished) {
      this.seek(0);
      s.finished = false;
      s.playing = true;
    } else s.playing = !s.playing;
    this.display.say(s.playing ? 'Playing.' : 'Paused.');
    this.display.updateButtons();
  }

  /** The playhead back to t = 0; the take is kept. */
  reset(): void {
    const s = this.state;
    if (!s.ready) return;
    if (s.modes.retime) this.host.cancelRetime();
    s.playing = false;
    s.finished = false;
    s.finalHash = null;
    this.seek(0);
    if (!s.fatal) this.display.hideError();
    this.display.say('Playhead at t = 0. The take is kept: Play replays it.');
    this.display.updateButtons();
  }

  /** The playhead to the end of the simulated take (the run's end: its verdict shows there). */
  toEnd(): void {
    const s = this.state;
    if (!s.usable || s.modes.retime) return;
    s.playing = false;
    this.seek(s.takeSteps);
    this.display.say(`Playhead at the end of the take, ${(s.takeSteps * s.dt).toFixed(3)} s.`);
    this.display.updateButtons();
  }

  /** Moves the playhead to `step` (after the seek in flight, if one is). */
  seek(step: number): void {
    if (this.seekInFlight) {
      this.seekWanted = step;
      return;
    }
    this.seekInFlight = true;
    this.sim.seek(step);
  }

  /** The worker's frame for a seek arrived at `stepCount`: send the latest wanted step, if another. */
  seekArrived(stepCount: number): void {
    this.seekInFlight = false;
    if (this.seekWanted >= 0 && this.seekWanted !== stepCount) this.seek(this.seekWanted);
    this.seekWanted = -1;
  }

  /** A drag on the timeline at take time `t`; `done` when the pointer is released. Playing pauses during it. */
  scrub(t: number, done: boolean): void {
    const s = this.state;
    if (!s.usable || s.modes.retime) return;
    if (!this.wasPlayingBeforeScrub && s.playing) {
      this.wasPlayingBeforeScrub = true;
      s.playing = false;
    }
    const step = Math.max(0, Math.min(s.takeSteps, Math.round(t / s.dt)));
    this.seek(step);
    if (done) {
      if (this.wasPlayingBeforeScrub) s.playing = true;
      this.wasPlayingBeforeScrub = false;
      this.display.say(`Playhead at ${(step * s.dt).toFixed(3)} s${step >= s.takeSteps && s.takeSteps > 0 ? ' (the end of the simulated take)' : ''}.`);
      this.display.updateButtons();
    }
  }

  setSpeed(speed: number): void {
    if (!this.state.clock.setSpeed(speed)) return;
    this.display.showSpeed(speed);
    this.display.say(`Speed ${speed === 1 ? 'real time' : `${speed}× (slow motion)`}.`);
  }
}
