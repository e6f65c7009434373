// The overlays drawn from the core's probe (analysis/probeTrack.ts) at the playhead:
// - contacts: each contact point with the surroundings, its force as a line (1 m per body weight),
//   and the whole contact force as an arrow from the centre of pressure;
// - balance: while the balance controller acts, the centre of mass's projection (a ring at the
//   support's height), the target it is held over (a cross), and a line from one to the other;
// - edge: the stabilizer's force as an arrow at the centre of mass (1 m per 300 N) while it acts;
//   the edge angle itself is the overlay bar's readout (edgeReadout).
// Each is a toggle; off, showAt() does nothing. Every object is made once and moved in place.
import { ArrowHelper, BufferAttribute, BufferGeometry, Group, LineBasicMaterial, LineSegments, Mesh, MeshBasicMaterial, Points, PointsMaterial, RingGeometry, Vector3 } from 'three';
import { BALANCE_FLOATS, CONTACT_FLOATS, NET_FLOATS, STABILIZER_FLOATS, probeSampleAt, type ProbeTrack } from '../analysis/probeTrack';

export interface ProbeFlags {
  contacts: boolean;
  balance: boolean;
  edge: boolean;
}

export const NO_PROBE_OVERLAYS: ProbeFlags = { contacts: false, balance: false, edge: false };

/** The most contacts drawn (the core's probe keeps 48 a step). */
const MAX_CONTACTS = 48;
/** Newtons of stabilizer force per metre of arrow. */
const STABILIZER_N_PER_M = 300;

export class ProbeOverlays {
  readonly object = new Group();
  private track: ProbeTrack | null = null;
  private flags: ProbeFlags = NO_PROBE_OVERLAYS;
  private shownAt = NaN;
  private readonly pointPositions = new Float32Array(3 * MAX_CONTACTS);
  private readonly points = new Points(new BufferGeometry(), new PointsMaterial({ color: '#5dff9b', size: 7, sizeAttenuation: false, depthTest: false }));
  private readonly forcePositions = new Float32Array(6 * MAX_CONTACTS);
  private readonly forces = new LineSegments(new BufferGeometry(), new LineBasicMaterial({ color: '#5dff9b', depthTest: false }));
  private readonly net = new ArrowHelper(new Vector3(0, 1, 0), new Vector3(), 1, '#19c26b', 0.14, 0.08);
  private readonly ring = new Mesh(new RingGeometry(0.06, 0.085, 24), new MeshBasicMaterial({ color: '#ffd23f', depthTest: false }));
  private readonly balancePositions = new Float32Array(18);
  private readonly balanceLines = new LineSegments(new BufferGeometry(), new LineBasicMaterial({ color: '#ff8c42', depthTest: false }));
  private readonly stabilizer = new ArrowHelper(new Vector3(1, 0, 0), new Vector3(), 1, '#c77dff', 0.12, 0.07);
  private readonly v = new Vector3();
  private contactsShown = 0;
  private balanceShown = false;
  private stabilizerShown = 0;

  constructor() {
    this.object.name = 'probe-overlays';
    this.points.geometry.setAttribute('position', new BufferAttribute(this.pointPositions, 3));
    this.forces.geometry.setAttribute('position', new BufferAttribute(this.forcePositions, 3));
    this.balanceLines.geometry.setAttribute('position', new BufferAttribute(this.balancePositions, 3));
    this.ring.rotation.x = -Math.PI / 2;
    this.points.name = 'overlay:contacts';
    this.balanceLines.name = 'overlay:balance';
    this.stabilizer.name = 'overlay:stabilizer';
    for (const o of [this.points, this.forces, this.net, this.ring, this.balanceLines, this.stabilizer]) {
      o.renderOrder = 6;
      o.frustumCulled = false;
      o.visible = false;
      this.object.add(o);
    }
    for (const a of [this.net, this.stabilizer]) {
      a.line.renderOrder = a.cone.renderOrder = 6;
      (a.line.material as LineBasicMaterial).depthTest = false;
      (a.cone.material as MeshBasicMaterial).depthTest = false;
    }
  }

  get any(): boolean {
    return this.flags.contacts || this.flags.balance || this.flags.edge;
  }

  get hasTrack(): boolean {
    return this.track !== null;
  }

  setTrack(track: ProbeTrack | null): void {
    this.track = track;
    this.shownAt = NaN;
    if (!track) this.hideAll();
  }

  setFlags(flags: ProbeFlags): void {
    this.flags = flags;
    this.shownAt = NaN;
    if (!this.any) this.hideAll();
  }

  /** Places the overlays as at take time t; returns whether anything changed. */
  showAt(t: number): boolean {
    const track = this.track;
    if (!track || !this.any || t === this.shownAt) return false;
    this.shownAt = t;
    const j = probeSampleAt(track, t);
    this.showContacts(track, j);
    this.showBalance(track, j);
    this.showStabilizer(track, j);
    return true;
  }

  /** The edge angle at time t (degrees; NaN without an edge model or a track): the bar's readout. */
  edgeAt(t: number): number {
    const track = this.track;
    return track ? track.edgeDeg[probeSampleAt(track, t)] : NaN;
  }

  /** What is drawn now, for tests: contacts, whether the balance marks show, the stabilizer's force (N; 0 none). */
  get state(): { contacts: number; balance: boolean; stabilizer: number } {
    return { contacts: this.contactsShown, balance: this.balanceShown, stabilizer: this.stabilizerShown };
  }

  private showContacts(track: ProbeTrack, j: number): void {
    const on = this.flags.contacts;
    const n = on ? Math.min(MAX_CONTACTS, track.contactCount[j]) : 0;
    this.contactsShown = n;
    this.points.visible = this.forces.visible = n > 0;
    const net = track.net.subarray(j * NET_FLOATS, j * NET_FLOATS + NET_FLOATS);
    const size = Math.hypot(net[0], net[1], net[2]);
    this.net.visible = on && size > 1 && !Number.isNaN(net[3]);
    if (n > 0) {
      const perM = 1 / track.weight;
      for (let k = 0; k < n; k++) {
        const c = (j * track.maxContacts + k) * CONTACT_FLOATS;
        const x = track.contacts[c], y = track.contacts[c + 1], z = track.contacts[c + 2];
        this.pointPositions[3 * k] = x;
        this.pointPositions[3 * k + 1] = y;
        this.pointPositions[3 * k + 2] = z;
        const f = 6 * k;
        this.forcePositions[f] = x;
        this.forcePositions[f + 1] = y;
        this.forcePositions[f + 2] = z;
        this.forcePositions[f + 3] = x + track.contacts[c + 3] * perM;
        this.forcePositions[f + 4] = y + track.contacts[c + 4] * perM;
        this.forcePositions[f + 5] = z + track.contacts[c + 5] * perM;
      }
      this.points.geometry.setDrawRange(0, n);
      this.forces.geometry.setDrawRange(0, 2 * n);
      (this.points.geometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
      (this.forces.geometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
    }
    if (this.net.visible) {
      this.net.position.set(net[3], net[4], net[5]);
      this.net.setDirection(this.v.set(net[0] / size, net[1] / size, net[2] / size));
      const length = Math.max(0.1, size / track.weight);
      this.net.setLength(length, Math.min(0.14, 0.3 * length), Math.min(0.08, 0.2 * length));
    }
  }

  private showBalance(track: ProbeTrack, j: number): void {
    const b = track.balance.subarray(j * BALANCE_FLOATS, j * BALANCE_FLOATS + BALANCE_FLOATS);
    const on = this.flags.balance && b[0] === 1;
    this.balanceShown = on;
    this.ring.visible = this.balanceLines.visible = on;
    if (!on) return;
    // At the support's height: the centre of mass's projection, the target, and a line between.
    const y = b[5];
    this.ring.position.set(b[1], y + 0.005, b[3]);
    const p = this.balancePositions, tx = b[7], tz = b[9], s = 0.07;
    put(p, 0, b[1], y, b[3]);
    put(p, 1, tx, y, tz);
    put(p, 2, tx - s, y, tz - s);
    put(p, 3, tx + s, y, tz + s);
    put(p, 4, tx - s, y, tz + s);
    put(p, 5, tx + s, y, tz - s);
    (this.balanceLines.geometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
  }

  private showStabilizer(track: ProbeTrack, j: number): void {
    const s = track.stabilizer.subarray(j * STABILIZER_FLOATS, j * STABILIZER_FLOATS + STABILIZER_FLOATS);
    const size = Math.hypot(s[1], s[2], s[3]);
    const on = this.flags.edge && s[0] === 1 && size > 1;
    this.stabilizer.visible = on;
    this.stabilizerShown = on ? size : 0;
    if (!on) return;
    const b = j * BALANCE_FLOATS;
    this.stabilizer.position.set(track.balance[b + 1], track.balance[b + 2], track.balance[b + 3]);
    this.stabilizer.setDirection(this.v.set(s[1] / size, s[2] / size, s[3] / size));
    const length = Math.max(0.1, size / STABILIZER_N_PER_M);
    this.stabilizer.setLength(length, Math.min(0.12, 0.3 * length), Math.min(0.07, 0.2 * length));
  }

  private hideAll(): void {
    for (const o of this.object.children) o.visible = false;
    this.contactsShown = 0;
    this.balanceShown = false;
    this.stabilizerShown = 0;
  }
}

function put(p: Float32Array, i: number, x: number, y: number, z: number): void {
  p[3 * i] = x;
  p[3 * i + 1] = y;
  p[3 * i + 2] = z;
}
