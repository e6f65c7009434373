// Keeps the take's probe track (analysis/probeTrack.ts) for the overlays that need the core's own
// readings and for the plot panel: while one of them is on, each finished take is simulated again
// on a pool worker with the probe on; off, nothing runs. A take that changes while its probe runs
// is probed again once that run ends (the older track is never shown for the newer take). The
// probe has a worker of its own (OptimizerPool.probe), so it never waits for an optimization.
import type { ProbeTrack } from '../analysis/probeTrack';
import type { Motion } from '../model/motion';
import type { OptimizerPool } from './OptimizerPool';
import { errText } from './Persistence';

export interface PhysicsProbeHost {
  currentMotion(): Motion;
  modelsBase: string;
  /** The track for the take on screen (null: none, or it is being made). */
  show(track: ProbeTrack | null): void;
  say(message: string): void;
}

export class PhysicsProbe {
  private wanted = false;
  /** The take on screen is finished (a driven take is probed once it is). */
  private complete = false;
  private track: ProbeTrack | null = null;
  private running = false;
  private again = false;
  /** Counts takes: a run's track is shown only if no newer take came while it ran. */
  private takeId = 0;

  constructor(private readonly pool: OptimizerPool, private readonly host: PhysicsProbeHost) {}

  /** Whether anything that reads the track is on. */
  setWanted(on: boolean): void {
    this.wanted = on;
    if (on && !this.track) this.request();
  }

  /** A new take (or the same take changed): its track is made again when wanted. */
  takeChanged(complete: boolean): void {
    this.takeId++;
    this.complete = complete;
    this.track = null;
    this.host.show(null);
    if (this.wanted) this.request();
  }

  get current(): ProbeTrack | null {
    return this.track;
  }

  private request(): void {
    if (!this.complete) return;
    if (this.running) {
      this.again = true;
      return;
    }
    this.running = true;
    const id = this.takeId;
    this.pool.probe(this.host.currentMotion().scene, this.host.modelsBase, this.host.currentMotion())
      .then((track) => {
        if (id !== this.takeId) return;
        this.track = track;
        this.host.show(track);
      })
      .catch((err) => this.host.say(`The overlays could not be computed: ${errText(err)}`))
      .finally(() => {
        this.running = false;
        if (this.again) {
          this.again = false;
          if (this.wanted && !this.track) this.request();
        }
      });
  }
}
