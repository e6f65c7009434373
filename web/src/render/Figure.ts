// The drawn character: one smooth skinned surface over the rigid links, built once from the character
// file, with a bone per body that is posed from the simulated frames. Each body's `look` says what
// its part is drawn as (a trunk broad at the shoulders, a head with a neck and a nose, a limb tapering
// joint to joint, a hand, a foot) and what covers it. Near a joint, vertices are blended between the
// two bodies it joins (linear blend skinning), so a knee bends instead of showing two capsules. Equipment
// stays rigid. Nothing here touches the physics: the bones are where the frames put the bodies.
import {
  Bone, BoxGeometry, BufferGeometry, CapsuleGeometry, Color, Float32BufferAttribute, LatheGeometry, Matrix4, Mesh, MeshStandardMaterial,
  Quaternion, Skeleton, SkinnedMesh, SphereGeometry, Uint16BufferAttribute, Uint32BufferAttribute, Vector2, Vector3, type Material, type Object3D,
} from 'three';
import type { BodyDef, CharacterDef } from '../model/character';
import type { LookFile } from '../model/schema/character';
import { FRAME_FLOATS_PER_BODY } from '../sim/abi';

type Part = NonNullable<LookFile['part']>;

const DEFAULT_COLOR = '#9aa4ad';
/** Influences per vertex: what three.js's skinning shader reads. */
const INFLUENCES = 4;
/** A body keeps at least this share of its own vertices however many joints it meets. */
const OWN_SHARE = 0.4;

const partOf = (b: BodyDef): Part => b.look?.part ?? 'limb';

/**
 * The merged surface of the skinned bodies, in the zero pose (world coordinates), with a colour,
 * up to four bone indices (body indices) and weights per vertex.
 */
export function figureGeometry(character: CharacterDef): BufferGeometry {
  const bodies = character.bodies;
  const bind = bodies.map((b) => new Matrix4().compose(new Vector3(...b.com), new Quaternion(...b.quaternion), new Vector3(1, 1, 1)));
  const skinned = bodies.map((b) => partOf(b) !== 'equipment');
  // The joints that blend: both bodies drawn in the skin.
  const blends = character.joints.flatMap((j) => {
    const a = character.bodyIndex(j.parent), c = character.bodyIndex(j.child);
    if (!skinned[a] || !skinned[c]) return [];
    const reach = Math.min(thickness(bodies[a]), thickness(bodies[c]));
    return [{ a, c, anchor: new Vector3(...j.anchor), axial: Math.min(0.06, Math.max(0.03, 0.8 * reach)), lateral: 2.5 * reach }];
  });
  const parts = bodies.map((b, i) => (skinned[i] ? localPart(b, character, bind[i]) : null));
  const vertexCount = parts.reduce((n, g) => n + (g?.getAttribute('position').count ?? 0), 0);
  const indexCount = parts.reduce((n, g) => n + (g ? (g.getIndex()?.count ?? g.getAttribute('position').count) : 0), 0);
  const positions = new Float32Array(3 * vertexCount), normals = new Float32Array(3 * vertexCount), colors = new Float32Array(3 * vertexCount);
  const skinIndex = new Uint16Array(INFLUENCES * vertexCount), skinWeight = new Float32Array(INFLUENCES * vertexCount);
  const index = new Uint32Array(indexCount);
  const p = new Vector3(), n = new Vector3(), toward = new Vector3(), rel = new Vector3();
  const color = new Color(), panelColor = new Color();
  // Scratch for one vertex's influences (its own body first), at most one per joint it meets.
  const bone = new Int32Array(blends.length + 1), weight = new Float64Array(blends.length + 1);
  let base = 0, at = 0;
  parts.forEach((geometry, bi) => {
    if (!geometry) return;
    const pos = geometry.getAttribute('position'), nor = geometry.getAttribute('normal');
    const b = bodies[bi];
    color.set(b.look?.color ?? DEFAULT_COLOR);
    const panel = b.look?.panel;
    if (panel) {
      panelColor.set(panel.color);
      toward.set(...panel.toward).normalize();
    }
    const com = new Vector3(...b.com);
    const mine = blends.filter((j) => j.a === bi || j.c === bi).map((j) => ({ ...j, other: j.a === bi ? j.c : j.a, into: com.clone().sub(j.anchor).normalize() }));
    for (let v = 0; v < pos.count; v++) {
      const o = base + v;
      n.fromBufferAttribute(nor, v);
      const c = panel && n.dot(toward) > panel.from ? panelColor : color;
      colors[3 * o] = c.r; colors[3 * o + 1] = c.g; colors[3 * o + 2] = c.b;
      p.fromBufferAttribute(pos, v).applyMatrix4(bind[bi]);
      positions[3 * o] = p.x; positions[3 * o + 1] = p.y; positions[3 * o + 2] = p.z;
      n.transformDirection(bind[bi]);
      normals[3 * o] = n.x; normals[3 * o + 1] = n.y; normals[3 * o + 2] = n.z;
      // Linear blend near each joint the body meets: half and half at the anchor, falling to none a
      // blend length into the body, and to none away from the joint's axis line.
      let count = 1, others = 0;
      for (const j of mine) {
        rel.subVectors(p, j.anchor);
        const s = rel.dot(j.into);
        const lateral = rel.addScaledVector(j.into, -s).length();
        const w = 0.5 * (1 - smoothstep(-j.axial, j.axial, s)) * (1 - smoothstep(0.5 * j.lateral, j.lateral, lateral));
        if (w <= 1e-4) continue;
        bone[count] = j.other;
        weight[count++] = w;
        others += w;
      }
      // The strongest INFLUENCES - 1 others (an insertion sort of a handful), then the body's own share.
      for (let i = 2; i < count; i++)
        for (let k = i; k > 1 && weight[k] > weight[k - 1]; k--) {
          const w = weight[k]; weight[k] = weight[k - 1]; weight[k - 1] = w;
          const q = bone[k]; bone[k] = bone[k - 1]; bone[k - 1] = q;
        }
      if (count > INFLUENCES) {
        for (let k = INFLUENCES; k < count; k++) others -= weight[k];
        count = INFLUENCES;
      }
      const scale = others > 1 - OWN_SHARE ? (1 - OWN_SHARE) / others : 1;
      bone[0] = bi;
      weight[0] = 1 - others * scale;
      for (let i = 0; i < INFLUENCES; i++) {
        skinIndex[INFLUENCES * o + i] = i < count ? bone[i] : 0;
        skinWeight[INFLUENCES * o + i] = i >= count ? 0 : i === 0 ? weight[0] : weight[i] * scale;
      }
    }
    const idx = geometry.getIndex();
    if (idx) for (let i = 0; i < idx.count; i++) index[at++] = base + idx.getX(i);
    else for (let i = 0; i < pos.count; i++) index[at++] = base + i;
    base += pos.count;
    geometry.dispose();
  });
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(positions, 3));
  g.setAttribute('normal', new Float32BufferAttribute(normals, 3));
  g.setAttribute('color', new Float32BufferAttribute(colors, 3));
  g.setAttribute('skinIndex', new Uint16BufferAttribute(skinIndex, 4));
  g.setAttribute('skinWeight', new Float32BufferAttribute(skinWeight, 4));
  g.setIndex(new Uint32BufferAttribute(index, 1));
  return g;
}

/** A body's smaller half-size across its length: a capsule's radius, a box's thinnest half side. */
function thickness(b: BodyDef): number {
  const s = b.shape;
  return s.type === 'box' ? 0.5 * Math.min(...s.size) : s.radius;
}

function smoothstep(a: number, b: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
}

/** The body's drawn part in its own frame (origin at the centre of mass, Y along the segment), before colour and skinning. */
function localPart(b: BodyDef, character: CharacterDef, bind: Matrix4): BufferGeometry {
  const s = b.shape;
  const inverse = bind.clone().invert();
  const local = (anchor: [number, number, number]) => new Vector3(...anchor).applyMatrix4(inverse);
  const parentJoint = character.joints.find((j) => j.child === b.name && partOf(bodyNamed(character, j.parent)) !== 'equipment');
  const childJoints = character.joints.filter((j) => j.parent === b.name && partOf(bodyNamed(character, j.child)) !== 'equipment');
  const part = partOf(b);
  if (s.type !== 'capsule' || part === 'hips' || part === 'foot') {
    if (s.type === 'box' && part === 'hips') return ellipsoid(0.55 * s.size[0], 0.75 * s.size[1], 0.62 * s.size[2]);
    if (s.type === 'box' && part === 'foot') return foot(s.size);
    return shapeGeometry(b);
  }
  const { radius: r, length: L } = s;
  const half = L / 2 + r;
  // Which end meets the parent: the anchor's side along Y (the top, for a body with no parent).
  const up = parentJoint ? Math.sign(local(parentJoint.anchor).y) || 1 : 1;
  const near = parentJoint ? local(parentJoint.anchor).y : up * (L / 2);
  if (part === 'head') {
    const head = ellipsoid(0.92 * r, L / 2 + 0.95 * r, 1.08 * r);
    const nose = ellipsoid(0.016, 0.026, 0.022).translate(0, -0.1 * half, 1.02 * r);
    const neckTop = up * 0.35 * half;
    const neckBase = near + up * 0.03;
    const neck = lathe((neckBase < neckTop ? [[0.055, neckBase], [0.05, 0.5 * (neckBase + neckTop)], [0.052, neckTop]] : [[0.052, neckTop], [0.05, 0.5 * (neckBase + neckTop)], [0.055, neckBase]]) as [number, number][], 14);
    return merge([head, nose, neck]);
  }
  if (part === 'trunk') {
    // From a little into the parent (the waist) to the far end (the neck).
    const start = near + up * (parentJoint ? 0.02 : 0), end = -up * half;
    const lo = Math.min(start, end), hi = Math.max(start, end);
    const rings: [number, number][] = [];
    for (let i = 0; i <= 16; i++) {
      const u = -1 + (2 * i) / 16;
      rings.push([r * Math.pow(Math.max(0, 1 - Math.pow(Math.abs(u), 4)), 0.25), lo + ((u + 1) / 2) * (hi - lo)]);
    }
    const g = lathe(rings, 24);
    const pos = g.getAttribute('position');
    for (let v = 0; v < pos.count; v++) {
      // Broad at the shoulders, flatter front to back (u: 0 at the waist end, 1 at the neck end).
      const u = (pos.getY(v) - start) / (end - start);
      pos.setX(v, pos.getX(v) * (1.02 + 0.6 * smoothstep(0.25, 0.8, u) - 0.25 * smoothstep(0.92, 1, u)));
      pos.setZ(v, pos.getZ(v) * 0.82);
    }
    g.computeVertexNormals();
    return g;
  }
  // A limb from its parent joint to its next joint (or its far end), tapering toward the far end.
  const next = childJoints.length === 1 ? local(childJoints[0].anchor).y : -up * (half - 0.3 * r);
  const far = part === 'hand' ? -up * (half - 0.11) : next;
  const rNear = r, rFar = part === 'hand' ? 0.62 * r : 0.8 * r;
  const rings: [number, number][] = [];
  const cap = (y: number, rr: number, outward: number, from: number, to: number) => {
    for (let i = from; i <= to; i++) {
      const a = (i / 6) * (Math.PI / 2);
      rings.push([rr * Math.sin(a), y + outward * rr * Math.cos(a)]);
    }
  };
  // Lathe points run from the lower end to the upper one.
  const [yLo, rLo, yHi, rHi] = near < far ? [near, rNear, far, rFar] : [far, rFar, near, rNear];
  cap(yLo, rLo, -1, 0, 6);
  for (let i = 1; i < 8; i++) {
    const t = i / 8;
    const belly = 1 + 0.07 * Math.sin(Math.PI * t);
    rings.push([(rLo + (rHi - rLo) * t) * belly, yLo + (yHi - yLo) * t]);
  }
  for (let i = 6; i >= 0; i--) {
    const a = (i / 6) * (Math.PI / 2);
    rings.push([rHi * Math.sin(a), yHi + rHi * Math.cos(a)]);
  }
  const limb = lathe(rings, 16);
  if (part !== 'hand') return limb;
  // The hand: a flat palm from the wrist past the capsule's end, the palm toward the body (x), a thumb
  // forward (z).
  const palmCentre = far - up * 0.075;
  const palm = ellipsoid(0.021, 0.072, 0.046).translate(0, palmCentre, 0);
  const thumb = ellipsoid(0.014, 0.034, 0.014).rotateX(up * 0.5).translate(0.004, far - up * 0.04, 0.04);
  return merge([limb, palm, thumb]);
}

function bodyNamed(character: CharacterDef, name: string): BodyDef {
  return character.bodies[character.bodyIndex(name)];
}

/** A body's collision shape as drawn for equipment (and for parts the look cannot shape). */
export function shapeGeometry(b: BodyDef): BufferGeometry {
  const s = b.shape;
  if (s.type === 'capsule') return new CapsuleGeometry(s.radius, s.length, 6, 18);
  if (s.type === 'box') return new BoxGeometry(...s.size);
  return new SphereGeometry(s.radius, 28, 18);
}

function ellipsoid(x: number, y: number, z: number): BufferGeometry {
  const g = new SphereGeometry(1, 20, 14);
  g.scale(x, y, z);
  g.computeVertexNormals();
  return g;
}

function lathe(points: [number, number][], segments: number): BufferGeometry {
  const g = new LatheGeometry(points.map(([x, y]) => new Vector2(Math.max(x, 1e-4), y)), segments);
  g.computeVertexNormals();
  return g;
}

/** A foot in its box: heel rounded, wider across the ball, lower toward the toes, a flat sole. */
function foot(size: [number, number, number]): BufferGeometry {
  const [w, h, d] = size;
  const g = new SphereGeometry(1, 18, 12);
  const pos = g.getAttribute('position');
  for (let v = 0; v < pos.count; v++) {
    const x = pos.getX(v), y = pos.getY(v), z = pos.getZ(v);
    const toe = Math.max(0, z);
    const top = y > 0 ? y * 0.65 * h * (1 - 0.45 * toe) : Math.max(y * 0.65 * h, -0.5 * h);
    pos.setXYZ(v, x * 0.5 * w * (0.88 + 0.22 * toe), top, z * 0.5 * d);
  }
  g.computeVertexNormals();
  return g;
}

/** One indexed geometry from several (positions and normals only). */
function merge(parts: BufferGeometry[]): BufferGeometry {
  const positions: number[] = [], normals: number[] = [], index: number[] = [];
  for (const g of parts) {
    const base = positions.length / 3;
    const p = g.getAttribute('position'), n = g.getAttribute('normal');
    for (let i = 0; i < p.count; i++) {
      positions.push(p.getX(i), p.getY(i), p.getZ(i));
      normals.push(n.getX(i), n.getY(i), n.getZ(i));
    }
    const idx = g.getIndex();
    if (idx) for (let i = 0; i < idx.count; i++) index.push(base + idx.getX(i));
    else for (let i = 0; i < p.count; i++) index.push(base + i);
    g.dispose();
  }
  const out = new BufferGeometry();
  out.setAttribute('position', new Float32BufferAttribute(positions, 3));
  out.setAttribute('normal', new Float32BufferAttribute(normals, 3));
  out.setIndex(index);
  return out;
}

/**
 * A drawn character: a bone per body (named `<tag>:<body>`, with `userData[tag]` the body's name) that
 * pose() places from the frames, the skinned surface over them, and equipment as rigid meshes carried
 * by their bones. `material` overrides the file's colours (the ghost); `geometry` is another figure's
 * of the same character, shared (it stays that figure's to dispose).
 */
export class Figure {
  readonly bones: Bone[];
  readonly skin: SkinnedMesh;
  private readonly rigid: Mesh[] = [];
  private readonly p0 = new Vector3();
  private readonly p1 = new Vector3();
  private readonly q0 = new Quaternion();
  private readonly q1 = new Quaternion();

  constructor(character: CharacterDef, tag: 'segment' | 'ghost' | 'onion', { material, geometry }: { material?: Material; geometry?: BufferGeometry } = {}) {
    this.bones = character.bodies.map((b) => {
      const bone = new Bone();
      bone.name = `${tag}:${b.name}`;
      bone.userData[tag] = b.name;
      bone.position.set(...b.com);
      bone.quaternion.set(...b.quaternion);
      bone.updateMatrixWorld(true);
      return bone;
    });
    const skinMaterial = material ?? new MeshStandardMaterial({ vertexColors: true, roughness: 0.5, metalness: 0 });
    this.skin = new SkinnedMesh(geometry ?? figureGeometry(character), skinMaterial);
    this.ownsGeometry = !geometry;
    this.skin.name = `${tag}:figure`;
    // The bind pose is the zero pose in world coordinates: the mesh sits at the origin.
    this.skin.bind(new Skeleton(this.bones), new Matrix4());
    this.skin.frustumCulled = false; // its bounds move with the bones
    this.skin.castShadow = !material;
    this.skin.receiveShadow = !material;
    character.bodies.forEach((b, i) => {
      if (partOf(b) !== 'equipment') return;
      const mesh = new Mesh(shapeGeometry(b), material ?? new MeshStandardMaterial({ color: b.look?.color ?? DEFAULT_COLOR, roughness: 0.35, metalness: 0.1 }));
      mesh.name = `${tag}:equipment:${b.name}`;
      mesh.castShadow = !material;
      mesh.receiveShadow = !material;
      this.bones[i].add(mesh);
      this.rigid.push(mesh);
    });
    this.ownsMaterial = !material;
  }

  private readonly ownsMaterial: boolean;
  private readonly ownsGeometry: boolean;

  /** Everything to add to (or remove from) the scene: the bones, then the skin. */
  get objects(): Object3D[] {
    return [...this.bones, this.skin];
  }

  /** Places the bones between two frames (alpha 0: `prev`, 1: `curr`), shifted by `offset`. */
  pose(prev: Float32Array, curr: Float32Array, alpha: number, offset?: Vector3): void {
    const n = Math.min(this.bones.length, Math.floor(curr.length / FRAME_FLOATS_PER_BODY));
    const a = alpha < 0 ? 0 : alpha > 1 ? 1 : alpha;
    for (let i = 0; i < n; i++) {
      const o = i * FRAME_FLOATS_PER_BODY;
      const bone = this.bones[i];
      this.p0.fromArray(prev, o);
      this.p1.fromArray(curr, o);
      bone.position.lerpVectors(this.p0, this.p1, a);
      if (offset) bone.position.add(offset);
      this.q0.fromArray(prev, o + 3);
      this.q1.fromArray(curr, o + 3);
      bone.quaternion.slerpQuaternions(this.q0, this.q1, a);
    }
  }

  /** Places the bones at pose `index` of a run of poses (each FRAME_FLOATS_PER_BODY floats per body). */
  poseAt(poses: Float32Array, index: number): void {
    const base = index * this.bones.length * FRAME_FLOATS_PER_BODY;
    for (let i = 0; i < this.bones.length; i++) {
      const o = base + i * FRAME_FLOATS_PER_BODY;
      this.bones[i].position.fromArray(poses, o);
      this.bones[i].quaternion.fromArray(poses, o + 3);
    }
  }

  set visible(on: boolean) {
    this.skin.visible = on;
    for (const m of this.rigid) m.visible = on;
  }

  dispose(): void {
    if (this.ownsGeometry) this.skin.geometry.dispose();
    this.skin.skeleton.dispose();
    if (this.ownsMaterial) (this.skin.material as Material).dispose();
    for (const m of this.rigid) {
      m.geometry.dispose();
      if (this.ownsMaterial) (m.material as Material).dispose();
    }
  }
}
