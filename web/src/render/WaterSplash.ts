// The entry drawn on the water: spray thrown up ballistically, a patch of foam and rings spreading
// out, all a pure function of the time since the entry (analysis/waterSplash.ts), so scrubbing back
// and forth shows the same splash. A clean entry (vertical, one hole) throws a few low drops and
// leaves a small boil; a flat one throws a wide, high crown. Built once, up to MAX_DROPS drops;
// showAt() only rewrites preallocated arrays and transforms.
import {
  BufferAttribute, BufferGeometry, CircleGeometry, Group, Mesh, MeshBasicMaterial, Points, PointsMaterial, RingGeometry,
} from 'three';
import type { Splash } from '../analysis/waterSplash';

const MAX_DROPS = 320;
const RINGS = 3;
const GRAVITY = 9.81;
/** Seconds after the entry that anything is still drawn. */
const LASTS_S = 4;

/** How big the splash is drawn, from 0 (a rip: vertical through one hole) to 1 (flat). */
export function splashSize(s: Splash): number {
  const tilt = Math.sin((Math.min(90, Math.max(0, s.angle)) * Math.PI) / 180);
  return Math.min(1, Math.max(0.04, 0.95 * tilt + 0.5 * Math.max(0, s.spread - 0.45)));
}

/** What the size means on screen: how many drops, thrown how fast, how wide the foam. */
export function splashLook(s: Splash): { drops: number; launch: number; foam: number; rise: number } {
  const k = splashSize(s);
  const launch = s.speed * (0.08 + 0.5 * k);
  return { drops: Math.round(30 + (MAX_DROPS - 30) * k), launch, foam: 0.25 + 0.5 * s.spread + 0.6 * k, rise: (launch * launch) / (2 * GRAVITY) };
}

/** A small deterministic generator (mulberry32), so every drop flies the same way every time. */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export class WaterSplash {
  readonly object = new Group();
  private splash: Splash | null = null;
  private look = { drops: 0, launch: 0, foam: 0, rise: 0 };
  /** Per drop: azimuth cos, sin, horizontal and vertical launch factors, delay, start radius. */
  private readonly drop = new Float32Array(MAX_DROPS * 6);
  private readonly positions = new Float32Array(MAX_DROPS * 3);
  private readonly dropGeometry = new BufferGeometry();
  private readonly points: Points;
  private readonly foam: Mesh;
  private readonly rings: Mesh[] = [];
  private shownAt = NaN;

  constructor() {
    this.object.name = 'splash';
    this.object.visible = false;
    this.dropGeometry.setAttribute('position', new BufferAttribute(this.positions, 3));
    this.points = new Points(this.dropGeometry, new PointsMaterial({ color: '#f4fbff', size: 0.05, transparent: true, opacity: 0.9, depthWrite: false }));
    this.points.frustumCulled = false;
    // Foam bright at the hole and fading to nothing at its rim (vertex alpha: the centre, then the rim).
    const disc = new CircleGeometry(1, 40);
    const alpha = new Float32Array(disc.getAttribute('position').count * 4).fill(1);
    for (let i = 1; i < alpha.length / 4; i++) alpha[4 * i + 3] = 0;
    disc.setAttribute('color', new BufferAttribute(alpha, 4));
    this.foam = new Mesh(disc, new MeshBasicMaterial({ color: '#f4fbff', vertexColors: true, transparent: true, opacity: 0, depthWrite: false }));
    this.foam.rotation.x = -Math.PI / 2;
    const ring = new RingGeometry(0.93, 1, 64);
    for (let k = 0; k < RINGS; k++) {
      const m = new Mesh(ring, new MeshBasicMaterial({ color: '#e8f6ff', transparent: true, opacity: 0, depthWrite: false }));
      m.rotation.x = -Math.PI / 2;
      this.rings.push(m);
    }
    this.object.add(this.points, this.foam, ...this.rings);
    this.object.renderOrder = 4;
  }

  /** The take's entry, or null (no water, or it never went in). */
  set(splash: Splash | null): void {
    this.splash = splash;
    this.shownAt = NaN;
    this.object.visible = false;
    this.object.userData.time = splash?.time ?? null;
    if (!splash) return;
    this.look = splashLook(splash);
    const k = splashSize(splash);
    const rnd = random(0x5eed);
    for (let i = 0; i < MAX_DROPS; i++) {
      const azimuth = 2 * Math.PI * rnd();
      // Steep for a clean entry's little column, spread wide for a flat one's crown.
      const elevation = ((88 - 38 * k - 12 * rnd()) * Math.PI) / 180;
      const f = 0.35 + 0.65 * rnd();
      const o = 6 * i;
      this.drop[o] = Math.cos(azimuth);
      this.drop[o + 1] = Math.sin(azimuth);
      this.drop[o + 2] = f * Math.cos(elevation);
      this.drop[o + 3] = f * Math.sin(elevation);
      this.drop[o + 4] = rnd() * (0.05 + 0.25 * k);
      this.drop[o + 5] = 0.05 + rnd() * (0.05 + 0.6 * splash.spread);
    }
    this.object.position.set(splash.point[0], splash.point[1], splash.point[2]);
  }

  /** Draws the splash as it is `t` seconds into the take; returns whether anything changed. */
  showAt(t: number): boolean {
    const s = this.splash;
    const tau = s ? t - s.time : -1;
    const on = s !== null && tau >= 0 && tau < LASTS_S;
    if (!on) {
      const was = this.object.visible;
      this.object.visible = false;
      this.shownAt = NaN;
      return was;
    }
    if (tau === this.shownAt) return false;
    this.shownAt = tau;
    this.object.visible = true;
    const { drops, launch, foam } = this.look;
    let shown = 0;
    for (let i = 0; i < drops; i++) {
      const o = 6 * i;
      const u = tau - this.drop[o + 4];
      if (u <= 0) continue;
      const y = launch * this.drop[o + 3] * u - 0.5 * GRAVITY * u * u;
      if (y < 0) continue; // back in the water
      const r = this.drop[o + 5] + launch * this.drop[o + 2] * u;
      this.positions[3 * shown] = this.drop[o] * r;
      this.positions[3 * shown + 1] = y + 0.01;
      this.positions[3 * shown + 2] = this.drop[o + 1] * r;
      shown++;
    }
    this.dropGeometry.setDrawRange(0, shown);
    (this.dropGeometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
    this.object.userData.drops = shown;
    const size = splashSize(s!);
    const fade = Math.exp(-tau / 1.4);
    this.foam.scale.setScalar(foam * (1 + 0.35 * tau));
    this.foam.position.y = 0.012;
    (this.foam.material as MeshBasicMaterial).opacity = (0.35 + 0.6 * size) * fade;
    for (let k = 0; k < RINGS; k++) {
      const m = this.rings[k], since = tau - 0.3 * k;
      m.visible = since > 0;
      if (!m.visible) continue;
      m.scale.setScalar(foam + (0.7 + 0.6 * size) * since);
      m.position.y = 0.01;
      (m.material as MeshBasicMaterial).opacity = (0.25 + 0.35 * size) * Math.max(0, 1 - since / (LASTS_S - 0.3 * k));
    }
    return true;
  }

  dispose(): void {
    this.dropGeometry.dispose();
    (this.points.material as PointsMaterial).dispose();
    this.foam.geometry.dispose();
    (this.foam.material as MeshBasicMaterial).dispose();
    this.rings[0].geometry.dispose();
    for (const m of this.rings) (m.material as MeshBasicMaterial).dispose();
  }
}
