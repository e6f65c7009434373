// A sport module: what a scene's sport adds to the sport-neutral core, page and CLI, through one
// small interface (as three.js's physics adapters put many engines behind one). The judge, the
// verdict panel's reading of a verdict, the gallery's reading of a preset's code, and how the CLI
// prints a verdict. Registered in sports/index.ts by the id scene files name.
import type { SceneBundle } from '../model/bundle';
import type { Motion } from '../model/motion';
import type { Goal } from '../model/goal';
import type { EntryMetrics, SimCore } from '../sim/SimCore';
import type { RunRecord } from './record';

/** What every sport's verdict has: the code, its name, one line, and the DD where one is known. */
export interface Verdict {
  code: string;
  name: string;
  summary: string;
  dd?: number;
}

export interface GalleryReading {
  /** The code as the gallery shows it ("101B", "bLTL"). */
  code: string;
  title: string;
  dd?: number;
  /** The gallery's section. */
  group: string;
  /** Orders presets in the gallery: the sport's digit first (1 diving, 2 aerials...), then its own order. */
  sortKey: string;
}

/** One line of a live readout (the gamepad mode's HUD): "speed" "42 km/h". */
export interface HudItem {
  label: string;
  value: string;
}

/**
 * A run's live readout, read from the take's record as the playhead moves (live or replaying):
 * `update` is called with the playhead's step, going forward; a step behind the last one starts
 * over. `read` gives the HUD's lines (one array, reused).
 */
export interface LiveReadout {
  update(record: RunRecord, step: number): void;
  read(): readonly HudItem[];
}

/** A named stunt to search for (sports/find.ts): how near a run's verdict is, and where to start. */
export interface FindTarget<V extends Verdict = Verdict> {
  code: string;
  /** Lower is nearer; below 1 only when the judge calls the run the target, cleanly. */
  score(verdict: V | null): number;
  /** The motions to start from, made from the nearest of the sport's presets: every one of them
   *  when several are as near (the search begins from whichever the judge scores nearest); empty
   *  when none fits. */
  seed(presets: readonly { code?: string; motion: Motion }[]): Motion[];
}

export interface Sport<V extends Verdict = Verdict> {
  id: string;
  /** The verdict on a recorded run, from its poses and contacts (and the core's sensors); null when
   *  there is nothing to judge (the character never left the ground). */
  judge(bundle: SceneBundle, record: RunRecord, sensors: EntryMetrics | undefined): V | null;
  /** The verdict panel beside the code and name: a good result, and the evidence, part by part. */
  view(verdict: V): { good: boolean; details: string[] };
  /** The panel's note when the run has no verdict. */
  noVerdict: string;
  /** A preset's code read for the gallery; undefined when it is not this sport's code. */
  readCode(code: string): GalleryReading | undefined;
  /** The verdict as `airtime sim` prints it (JSON). */
  toJson(verdict: V): unknown;
  /** What the timing optimizer minimises, read from the core's sensors as the run goes; null
   *  until it is known (the optimizer steps on until then, or the run ends without one). */
  timingCost(core: SimCore): number | null;
  /** The cost as it builds up through the run, for the plot panel (null until it starts); without
   *  it the plot shows timingCost from when it is known. */
  costSoFar?(core: SimCore): number | null;
  /** A run's score to race against (higher is better): the best run so far is the ghost when the
   *  rider rides again from an earlier point. Without it, the longer run is the better. */
  raceScore?(verdict: V): number;
  /** A live readout for the HUD (the gamepad snowboarder: speed, airtime, spin, gates, time). */
  liveReadout?(bundle: SceneBundle): LiveReadout;
  /** A challenge's goal against a verdict: what it asks in words, and whether this run does it. */
  goal?: {
    describe(goal: Goal): string;
    check(goal: Goal, verdict: V | null): { met: boolean; why: string };
    /** The goal a verdict meets, to challenge others with (null: nothing to challenge). */
    fromVerdict(verdict: V): Goal | null;
  };
  /** "Find me a …": the named stunt as a search target, or null when `code` is not one of this sport's. */
  findTarget?(code: string): FindTarget<V> | null;
  /** `airtime audit`: a Markdown table of the physics checks the sport's presets are held to. */
  audit?: { header: string; line(core: SimCore, bundle: SceneBundle, motion: Motion, name: string): string };
}
