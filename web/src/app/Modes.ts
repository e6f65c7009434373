// The page's modes as an explicit state machine. Normal editing can start a retiming run or a
// timing optimization; each goes back to normal when it ends or is cancelled; one never turns into
// the other (a retiming run would change the events an optimization is sampling, and the reverse).
// Whether the simulation is ready, failed, playing or finished is the transport's business, not a
// mode: it gates the commands but does not change what they mean. DOM-free (tests/modes.test.ts).
import type { RetimeRun } from './RetimeRun';

export type ModeName = 'normal' | 'retime' | 'optimize';

/** The allowed transitions: from each mode, the modes it may go to. */
export const TRANSITIONS: Readonly<Record<ModeName, readonly ModeName[]>> = {
  normal: ['retime', 'optimize'],
  retime: ['normal'],
  optimize: ['normal'],
};

export class Modes {
  private current: ModeName = 'normal';
  private run: RetimeRun | null = null;

  get mode(): ModeName {
    return this.current;
  }
  /** The retiming run, while in retime mode. */
  get retime(): RetimeRun | null {
    return this.run;
  }
  get optimizing(): boolean {
    return this.current === 'optimize';
  }

  can(to: ModeName): boolean {
    return TRANSITIONS[this.current].includes(to);
  }

  /** Enters retime mode with `run`; false (nothing changes) when not allowed from here. */
  startRetime(run: RetimeRun): boolean {
    if (!this.go('retime')) return false;
    this.run = run;
    return true;
  }

  /** Enters optimize mode; false (nothing changes) when not allowed from here. */
  startOptimize(): boolean {
    return this.go('optimize');
  }

  /** Leaves `mode` for normal; false when the page is not in `mode` (a stale end is ignored). */
  finish(mode: Exclude<ModeName, 'normal'>): boolean {
    if (this.current !== mode) return false;
    this.go('normal');
    this.run = null;
    return true;
  }

  private go(to: ModeName): boolean {
    if (!this.can(to)) return false;
    this.current = to;
    return true;
  }
}
