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
  private seekSent = 0;
  private wasPlayingBeforeScrub = false;

  constructor(
    private readonly state: AppState,
    private readonly display: Display,
    private readonly sim: Pick<SimPort, 'seek'>,
    private readonly host: TransportHost,
  ) {}

  /** Stops playing, forward or backward, at the normal rate. */
  private halt(): void {
    const s = this.state;
    s.playing = false;
    s.reverse = false;
    s.clock.rate = 1;
  }

  togglePlay(): void {
    const s = this.state;
    if (!s.usable) return;
    s.reverse = false;
    s.clock.rate = 1;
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
    this.halt();
    s.finished = false;
    s.finalHash = null;
    this.seek(0);
    if (!s.fatal) this.display.hideError();
    this.display.say('Playhead at t = 0. The take is kept: Play replays it.');
    this.display.updateButtons();
  }

  /** Where the playhead is going: the latest step asked for while a seek is out, else the worker's. */
  private get target(): number {
    return this.seekInFlight ? (this.seekWanted >= 0 ? this.seekWanted : this.seekSent) : this.state.playheadStep;
  }

  /** ←/→: `frames` frames of 1/60 s back (negative) or on, paused; clamped to the simulated take. */
  stepFrames(frames: number): void {
    const s = this.state;
    if (!s.usable || s.modes.retime) return;
    this.halt();
    const per = Math.max(1, Math.round(1 / 60 / s.dt));
    const step = Math.max(0, Math.min(s.takeSteps, this.target + frames * per));
    this.seek(step);
    this.display.say(`Playhead at ${(step * s.dt).toFixed(3)} s.`);
    this.display.updateButtons();
  }

  /** J / K / L (`arg` 0, 1, 2): play backward, pause, play forward; J or L again doubles the rate, to 4x. */
  shuttle(arg: number): void {
    const s = this.state;
    if (!s.usable || s.modes.retime) return;
    if (arg === 1) {
      this.halt();
      this.seekWanted = -1; // a backward play's queued seek is dropped: the playhead stops here
      this.display.say('Paused.');
      this.display.updateButtons();
      return;
    }
    const back = arg === 0;
    s.clock.rate = s.playing && s.reverse === back ? Math.min(4, s.clock.rate * 2) : 1;
    if (!back && s.finished) {
      this.seek(0);
      s.finished = false;
    }
    s.reverse = back;
    s.playing = true;
    this.display.say(`Playing ${back ? 'backward' : 'forward'}${s.clock.rate > 1 ? ` at ${s.clock.rate}x` : ''}.`);
    this.display.updateButtons();
  }

  /** A frame of backward play: `steps` back from where the playhead is going; stops at t = 0. */
  reverseBy(steps: number): void {
    const s = this.state;
    const step = Math.max(0, this.target - steps);
    this.seek(step);
    if (step === 0) {
      this.halt();
      this.display.updateButtons();
    }
  }

  /** [ and ]: the loop's start or end at the playhead (the other end defaults to the take's ends); \ clears it. */
  setLoop(end: 'from' | 'to' | 'clear'): void {
    const s = this.state;
    if (!s.usable) return;
    if (end === 'clear') {
      s.loop = null;
      this.display.showLoop();
      return this.display.say('Loop cleared.');
    }
    const at = this.target;
    const from = end === 'from' ? at : Math.min(s.loop?.from ?? 0, at);
    const to = end === 'to' ? at : Math.max(s.loop?.to ?? s.takeSteps, at);
    if (to - from < 2) return this.display.say('A loop needs its end after its start.');
    s.loop = { from, to };
    this.display.showLoop();
    this.display.say(`Loop from ${(from * s.dt).toFixed(3)} s to ${(to * s.dt).toFixed(3)} s (\\ clears it).`);
  }

  /** Each frame while playing: past the loop's end (or, backward, before its start) the playhead wraps. */
  wrapLoop(): void {
    const s = this.state;
    const l = s.loop;
    if (!l || !s.playing || this.seekInFlight) return;
    if (!s.reverse && s.playheadStep >= l.to) this.seek(l.from);
    else if (s.reverse && s.playheadStep <= l.from) this.seek(l.to);
  }

  get seeking(): boolean {
    return this.seekInFlight;
  }

  /** The playhead to the end of the simulated take (the run's end: its verdict shows there). */
  toEnd(): void {
    const s = this.state;
    if (!s.usable || s.modes.retime) return;
    this.halt();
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
    this.seekSent = step;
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
