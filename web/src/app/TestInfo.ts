// What automated tests may read of the page (window.__airtime): read-only, never an input.
// DOM-free: the view is read through a small interface (tests/testInfo.test.ts).
import type { MotionEvent } from '../model/motion';
import type { EntryMetrics } from '../sim/SimCore';
import type { AppState } from './AppState';
import type { ModeName } from './Modes';
import { copyEvents } from './TakeEdits';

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
  /** The names of the 3D scene's top-level objects (segments, terrain, copings...). */
  readonly sceneObjectNames: string[];
  /** Line segments of the take's edge tracks, and how many are drawn (those laid down by the playhead). */
  /** The take's splash on the water: whether it is drawn now, its drops in the air, its time (null: none). */
  readonly splash: { shown: boolean; drops: number; time: number | null };
  /** The physics overlays: which are on, and what they draw now. */
  readonly overlays: { flags: object; comPoints: number; parabola: boolean; momentum: number; onions: number; contacts: number; balance: boolean; stabilizer: number; probed: boolean } | null;
  readonly trackSegments: number;
  readonly trackSegmentsShown: number;
  /** A body's on-screen centre in page CSS pixels (null without a 3D view). */
  project(bodyName: string): { x: number; y: number; visible: boolean } | null;
  projectGhost(bodyName: string): { x: number; y: number; visible: boolean } | null;
  /** A body's drawn world position (null without a 3D view): what a scripted player steers by. */
  bodyPosition(bodyName: string): [number, number, number] | null;
  /** The camera: its preset, whether it follows, and its world position (null without a 3D view). */
  readonly camera: { view: string; following: boolean; position: [number, number, number] } | null;
}

/** What the test hook reads of the 3D view (SceneView). */
export interface InspectableView {
  readonly segments: readonly { userData: Record<string, unknown>; position: { x: number; y: number; z: number } }[];
  readonly scene: { readonly children: readonly { name: string; visible?: boolean; userData: Record<string, unknown> }[] };
  readonly canvas: { getBoundingClientRect(): { left: number; top: number } };
  readonly framesRendered: number;
  readonly ghostVisible: boolean;
  project(i: number): { x: number; y: number; visible: boolean };
  projectGhost(i: number): { x: number; y: number; visible: boolean };
  readonly view: string;
  readonly following: boolean;
  readonly overlayState?: { flags: { readonly [k: string]: boolean } | object; comPoints: number; parabola: boolean; momentum: number; onions: number; contacts: number; balance: boolean; stabilizer: number; probed: boolean };
  readonly camera: { position: { x: number; y: number; z: number } };
}

/** The parts of the app the test hook reads. */
export interface TestSources {
  state: AppState;
  frames: { readonly time: number; readonly received: number };
  pool: { readonly size: number };
  /** The 3D view once it has started (null before, or without WebGL). */
  view: () => InspectableView | null;
}

/** The read-only hook (window.__airtime): live getters over the app's state, copies of lists. */
export function testInfo({ state: s, frames, pool, view }: TestSources): TestInfo {
  const proj = (ghost: boolean, name: string) => {
    const v = view();
    const i = v ? v.segments.findIndex((seg) => seg.userData.segment === name) : -1;
    if (!v || i < 0) return null;
    const p = ghost ? v.projectGhost(i) : v.project(i);
    const r = v.canvas.getBoundingClientRect();
    return { x: r.left + p.x, y: r.top + p.y, visible: p.visible };
  };
  return Object.freeze({
    get ready() { return s.ready; },
    get time() { return frames.time; },
    get events() { return copyEvents(s.events); },
    get finishedHash() { return s.finalHash; },
    get takeHash() { return s.takeHash; },
    get takeCost() { return s.takeCost; },
    get verdictCode() { return s.verdict?.code ?? null; },
    get takeSteps() { return s.takeSteps; },
    get framesRendered() { return view()?.framesRendered ?? 0; },
    get framesReceived() { return frames.received; },
    get segmentCount() { const v = view(); return v ? v.scene.children.filter((c) => c.userData.segment !== undefined).length : 0; },
    get playing() { return s.playing; },
    get speed() { return s.clock.speed; },
    get metrics() { return s.metrics ? { ...s.metrics } : null; },
    get lastError() { return s.lastError; },
    get undoDepth() { return s.edits.undoDepth; },
    get redoDepth() { return s.edits.redoDepth; },
    get retiming() { return s.modes.retime !== null; },
    get optimizing() { return s.modes.optimizing; },
    get mode() { return s.modes.mode; },
    get ghostSteps() { return s.ghostSteps; },
    get ghostVisible() { return view()?.ghostVisible ?? false; },
    get selected() { return s.selected; },
    get poolSize() { return pool.size; },
    get busy() { return s.takeHash === null && s.modes.retime === null; },
    segmentNames: () => view()?.segments.map((seg) => String(seg.userData.segment)) ?? [],
    get sceneObjectNames() { const v = view(); return v ? v.scene.children.map((c) => c.name) : []; },
    get overlays() { return view()?.overlayState ?? null; },
    get splash() {
      const o = view()?.scene.children.find((c) => c.name === 'splash');
      return { shown: o?.visible === true, drops: Number(o?.visible ? o.userData.drops ?? 0 : 0), time: typeof o?.userData.time === 'number' ? o.userData.time : null };
    },
    get trackSegments() { return Number(view()?.scene.children.find((c) => c.name === 'tracks')?.userData.segments ?? 0); },
    get trackSegmentsShown() { return Number(view()?.scene.children.find((c) => c.name === 'tracks')?.userData.shown ?? 0); },
    project: (name: string) => proj(false, name),
    projectGhost: (name: string) => proj(true, name),
    get camera() {
      const v = view();
      if (!v) return null;
      const p = v.camera.position;
      return { view: v.view, following: v.following, position: [p.x, p.y, p.z] as [number, number, number] };
    },
    bodyPosition: (name: string) => {
      const seg = view()?.segments.find((g) => g.userData.segment === name);
      return seg ? [seg.position.x, seg.position.y, seg.position.z] as [number, number, number] : null;
    },
  });
}
