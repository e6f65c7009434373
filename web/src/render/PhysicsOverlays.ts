// The physics overlays, drawn from the take's overlay track (analysis/overlays.ts) at the playhead:
// the centre of mass's path so far and its point, a line from it straight down to the level of the
// lowest body (its projection on the support when standing), the ballistic parabola of the flight under way (from its take-off state), and the
// angular momentum about the centre of mass as an arrow (1 m per 40 kg m²/s). Each is a toggle;
// off, showAt() does nothing. Built once per take; showAt() moves preallocated objects only.
import { ArrowHelper, BufferAttribute, BufferGeometry, Group, Line, LineBasicMaterial, LineDashedMaterial, Mesh, MeshBasicMaterial, SphereGeometry, Vector3 } from 'three';
import type { OverlayTrack } from '../analysis/overlays';

export interface OverlayFlags {
  com: boolean;
  parabola: boolean;
  momentum: boolean;
  onion: boolean;
}

export const NO_OVERLAYS: OverlayFlags = { com: false, parabola: false, momentum: false, onion: false };

const PARABOLA_POINTS = 64;
/** Metres of arrow per kg m²/s of angular momentum. */
const MOMENTUM_SCALE = 1 / 40;

export class PhysicsOverlays {
  readonly object = new Group();
  private track: OverlayTrack | null = null;
  private flags: OverlayFlags = NO_OVERLAYS;
  private readonly path = new Line(new BufferGeometry(), new LineBasicMaterial({ color: '#ffd23f', transparent: true, opacity: 0.9, depthTest: false }));
  private readonly dot = new Mesh(new SphereGeometry(0.05, 12, 8), new MeshBasicMaterial({ color: '#ffd23f', depthTest: false }));
  private readonly drop = new Line(new BufferGeometry(), new LineDashedMaterial({ color: '#ffd23f', dashSize: 0.08, gapSize: 0.06, depthTest: false }));
  private readonly dropPoints = new Float32Array(6);
  /** The drop's dash distances (0 at the centre of mass, its length at the floor), set in place. */
  private readonly dropDistances = new Float32Array(2);
  private readonly arc = new Line(new BufferGeometry(), new LineDashedMaterial({ color: '#7fe3ff', dashSize: 0.12, gapSize: 0.08, depthTest: false }));
  private readonly arcPoints = new Float32Array(3 * PARABOLA_POINTS);
  private arcFlight = -1;
  private readonly arrow = new ArrowHelper(new Vector3(1, 0, 0), new Vector3(), 1, '#ff5ec4', 0.16, 0.09);
  private readonly v = new Vector3();
  private shownAt = NaN;

  constructor() {
    this.object.name = 'overlays';
    this.drop.geometry.setAttribute('position', new BufferAttribute(this.dropPoints, 3));
    this.drop.geometry.setAttribute('lineDistance', new BufferAttribute(this.dropDistances, 1));
    this.arc.geometry.setAttribute('position', new BufferAttribute(this.arcPoints, 3));
    this.path.name = 'overlay:com-path';
    this.arc.name = 'overlay:parabola';
    this.arrow.name = 'overlay:momentum';
    for (const o of [this.path, this.dot, this.drop, this.arc, this.arrow]) {
      o.renderOrder = 5;
      o.frustumCulled = false;
      o.visible = false;
      this.object.add(o);
    }
    this.arrow.line.renderOrder = this.arrow.cone.renderOrder = 5;
    (this.arrow.line.material as LineBasicMaterial).depthTest = false;
    (this.arrow.cone.material as MeshBasicMaterial).depthTest = false;
  }

  get any(): boolean {
    return this.flags.com || this.flags.parabola || this.flags.momentum;
  }

  setTrack(track: OverlayTrack | null): void {
    this.track = track;
    this.arcFlight = -1;
    this.shownAt = NaN;
    this.path.geometry.dispose();
    this.path.geometry = new BufferGeometry();
    if (track) this.path.geometry.setAttribute('position', new BufferAttribute(track.com, 3));
    this.path.geometry.setDrawRange(0, 0);
    if (!track) for (const o of this.object.children) o.visible = false;
  }

  setFlags(flags: OverlayFlags): void {
    this.flags = flags;
    this.shownAt = NaN;
    if (!this.any) for (const o of this.object.children) o.visible = false;
  }

  /** Places the overlays as at take time t; returns whether anything changed. */
  showAt(t: number): boolean {
    const track = this.track;
    if (!track || !this.any) return false;
    if (t === this.shownAt) return false;
    this.shownAt = t;
    const samples = track.com.length / 3;
    const j = Math.max(0, Math.min(samples - 1, Math.round(t / track.every)));
    const c = this.v.fromArray(track.com, 3 * j);
    const { com, parabola, momentum } = this.flags;
    this.path.visible = this.dot.visible = this.drop.visible = com;
    if (com) {
      this.path.geometry.setDrawRange(0, j + 1);
      this.dot.position.copy(c);
      const floor = lowestBody(track, t);
      const p = this.dropPoints;
      p[0] = p[3] = c.x;
      p[1] = c.y;
      p[4] = floor;
      p[2] = p[5] = c.z;
      this.dropDistances[1] = Math.max(0, c.y - floor);
      (this.drop.geometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
      (this.drop.geometry.getAttribute('lineDistance') as BufferAttribute).needsUpdate = true;
    }
    let f = -1;
    for (let k = 0; k < track.flights.length && f < 0; k++) if (t >= track.flights[k].start - 1e-9 && t <= track.flights[k].end + 0.5) f = k;
    this.arc.visible = parabola && f >= 0;
    if (this.arc.visible && f !== this.arcFlight) {
      this.arcFlight = f;
      const fl = track.flights[f];
      const span = fl.end - fl.start;
      for (let i = 0; i < PARABOLA_POINTS; i++) {
        const tau = (span * i) / (PARABOLA_POINTS - 1);
        this.arcPoints.set([fl.p[0] + fl.v[0] * tau, fl.p[1] + fl.v[1] * tau + 0.5 * track.gravity * tau * tau, fl.p[2] + fl.v[2] * tau], 3 * i);
      }
      (this.arc.geometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
      this.arc.geometry.computeBoundingSphere();
      this.arc.computeLineDistances();
    }
    const L = this.v.fromArray(track.momentum, 3 * j);
    const size = L.length();
    this.arrow.visible = momentum && size > 0.5;
    this.momentumShown = this.arrow.visible ? size : 0;
    if (this.arrow.visible) {
      this.arrow.position.fromArray(track.com, 3 * j);
      this.arrow.setDirection(L.divideScalar(size));
      const length = Math.max(0.15, size * MOMENTUM_SCALE);
      this.arrow.setLength(length, Math.min(0.16, 0.3 * length), Math.min(0.09, 0.2 * length));
    }
    return true;
  }

  /** What is drawn now: the path's points, whether the parabola shows, the arrow's momentum (0: none). */
  get state(): { comPoints: number; parabola: boolean; momentum: number } {
    return { comPoints: this.path.visible ? this.path.geometry.drawRange.count : 0, parabola: this.arc.visible, momentum: this.arrow.visible ? this.momentumShown : 0 };
  }

  private momentumShown = 0;
}

/** The height of the lowest body centre in the pose nearest t, less 4 cm (about a sole's depth). */
function lowestBody(track: OverlayTrack, t: number): number {
  const n = track.bodies, count = track.poses.length / (7 * n);
  const j = Math.max(0, Math.min(count - 1, Math.round(t / track.poseEvery)));
  let y = Infinity;
  for (let i = 0; i < n; i++) y = Math.min(y, track.poses[(j * n + i) * 7 + 1]);
  return y - 0.04;
}
