// What automated tests may read of the page (window.__airtime): read-only, never an input.
import type { MotionEvent } from '../model/motion';
import type { EntryMetrics } from '../sim/SimCore';
import type { ModeName } from './Modes';

export interface TestInfo {
  readonly ready: boolean;
  readonly time: number;
  readonly events: MotionEvent[];
  /** Hash of the final state when the playhead reached the end of the take (null elsewhere). */
  readonly finishedHash: string | null;
  /** Final hash of the current take, known as soon as it is simulated to its end. */
  readonly takeHash: string | null;
  /** Entry cost of the current take (null before it is simulated to the end, or without entry). */
  readonly takeCost: number | null;
  readonly verdictCode: string | null;
  readonly takeSteps: number;
  readonly framesRendered: number;
  readonly framesReceived: number;
  readonly segmentCount: number;
  readonly playing: boolean;
  readonly speed: number;
  readonly metrics: EntryMetrics | null;
  readonly lastError: string | null;
  readonly undoDepth: number;
  readonly redoDepth: number;
  readonly retiming: boolean;
  readonly optimizing: boolean;
  /** The mode (Modes.ts): normal, retime or optimize. */
  readonly mode: ModeName;
  readonly ghostSteps: number;
  readonly ghostVisible: boolean;
  readonly selected: number;
  readonly poolSize: number;
  /** Edits sent to the worker whose resimulated take has not come back yet. */
  readonly busy: boolean;
  segmentNames(): string[];
  /** A body's on-screen centre in page CSS pixels (null without a 3D view). */
  project(bodyName: string): { x: number; y: number; visible: boolean } | null;
  projectGhost(bodyName: string): { x: number; y: number; visible: boolean } | null;
}
