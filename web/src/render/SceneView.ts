// The 3D view: the character drawn over its rigid links (render/Figure.ts), the scene's
// statics, scenery and water, sky and sun, and a camera that follows one body at the scene's offset
// while the user orbits it. Poses are interpolated between the last two frames from the worker
// with preallocated scratch objects: nothing is allocated per rendered frame.
import {
  ACESFilmicToneMapping, ArrowHelper, BackSide, Bone, BoxGeometry, BufferGeometry, CatmullRomCurve3, Color, DirectionalLight, DoubleSide,
  Float32BufferAttribute, Fog, FogExp2, HemisphereLight, Mesh, MeshStandardMaterial, PCFShadowMap, PerspectiveCamera,
  LineBasicMaterial, LineSegments, PlaneGeometry, Scene, ShaderMaterial, SphereGeometry, SRGBColorSpace, TubeGeometry, Vector3, WebGLRenderer,
  type Material,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { SceneBundle } from '../model/bundle';
import type { CharacterDef } from '../model/character';
import type { HeightGrid } from '../model/scene';
import type { EdgeTrack } from '../analysis/edgeTracks';
import { WebGLUnavailableError, type CameraView } from './cameraViews';
import { Figure } from './Figure';
import { WaterSplash } from './WaterSplash';
import { NO_OVERLAYS, PhysicsOverlays, type OverlayFlags } from './PhysicsOverlays';
import { OnionSkins } from './OnionSkins';
import { ProbeOverlays, type ProbeFlags } from './ProbeOverlays';
import type { ProbeTrack } from '../analysis/probeTrack';
import type { OverlayTrack } from '../analysis/overlays';
import type { Splash } from '../analysis/waterSplash';


const SKY_TOP = '#5f9fd6';
const SKY_HORIZON = '#dbe8f2';
/** A pipe's coping (the lip of each wall). */
const COPING = '#1d3f8f';
/** Edge tracks in the snow. */
const TRACK = '#7d93ad';
/** Tracks sit this far above the surface, out of its depth fight. */
const TRACK_LIFT = 0.012;
/** The longest the first draw of a scene waits for its shaders to compile in the background. */
const COMPILE_WAIT_MS = 4000;

/** Segments dressed in the swimsuit colour; the rest is skin. */
/** Equipment (a ski, a board: a body with a sidecut, or made of a "... base") in its own colour. */

export interface ScreenPoint {
  x: number;
  y: number;
  /** In front of the camera and inside the view. */
  visible: boolean;
}

/** The camera presets (SceneView.setView). */

export class SceneView {
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(40, 1, 0.05, 2000);
  readonly controls: OrbitControls;
  /** The drawn character; its bones are the bodies, in body order. */
  private figure: Figure | null = null;
  private character: CharacterDef | null = null;
  /** The ghost: the take before the last optimization, translucent, beside the character. */
  private ghost: Figure | null = null;
  private ghostMaterial = new MeshStandardMaterial({
    color: '#9fd0ff', roughness: 0.4, metalness: 0, transparent: true, opacity: 0.38, depthWrite: false,
    emissive: new Color('#2a5f8f'), emissiveIntensity: 0.35,
  });
  /** World offset of the ghost from the character's path (sideways, so both stay visible). */
  readonly ghostOffset = new Vector3(0.85, 0, 0);
  private ghostShown = false;
  framesRendered = 0;

  private world: (Mesh | HemisphereLight | DirectionalLight)[] = [];
  /** The take's tracks in the snow (setTracks): one object, rebuilt once per take. */
  private trackTimes = new Float32Array(0);
  private tracksShown = -1;
  private readonly tracks = new LineSegments(new BufferGeometry(), new LineBasicMaterial({ color: TRACK, transparent: true, opacity: 0.55 }));
  private sun = new DirectionalLight('#fff3df', 2.4);
  private hemi = new HemisphereLight('#dcecff', '#6d604f', 1.1);
  private followIndex = 0;
  /** The scene camera's lag (s) and the time of the last render (ms), for the smoothed follow. */
  private lag = 0;
  private lastRender = 0;
  private offset = new Vector3(6, 1.5, 2);
  /** The scene's own camera (its offset and chase), which `setView('default')` and a reset go back to. */
  private readonly sceneOffset = new Vector3(6, 1.5, 2);
  private sceneChase = 0;
  /** The camera preset on screen, and whether the camera follows the body. */
  view: CameraView = 'default';
  following = true;
  private surfaceY = -Infinity;
  private airFog = new Fog(SKY_HORIZON, 80, 420);
  private waterFog = new FogExp2('#1d5f86', 0.09);
  private airBackground = new Color(SKY_HORIZON);
  private waterBackground = new Color('#134c6e');
  private sky: Mesh;
  private placed = false;
  /** Something changed since the last render (poses, size, scene, camera). */
  private dirty = true;
  private readonly resizeObserver: ResizeObserver;
  // Scratch objects for interpolation and following.
  private readonly p0 = new Vector3();
  private readonly p1 = new Vector3();
  private readonly target = new Vector3();
  private readonly delta = new Vector3();
  private readonly projected = new Vector3();
  /** The chase camera (scene camera.chase: look-ahead seconds; 0 off): the body's last position,
   *  its smoothed velocity and heading (horizontal unit). */
  private chase = 0;
  /** The stabilizer's force (the paper's Figure 9), drawn from its body while it acts; the body's
   *  segment index, -1 for none. */
  private readonly splash = new WaterSplash();
  private readonly overlays = new PhysicsOverlays();
  private overlayTrack: OverlayTrack | null = null;
  private overlayFlags: OverlayFlags = NO_OVERLAYS;
  private readonly onions = new OnionSkins();
  private readonly probeOverlays = new ProbeOverlays();
  /** Called right after each draw, while the canvas still holds the picture (the video export). */
  afterRender: (() => void) | null = null;
  /** Scenes built so far, and whether the last one's shaders are still compiling (build). */
  private builds = 0;
  private compiling = true; // nothing to draw before the first build
  /** Whether the scene built last has had poses yet. */
  private posed = false;
  private readonly forceArrow = new ArrowHelper(new Vector3(1, 0, 0), new Vector3(), 1, '#ff6a3d', 0.18, 0.1);
  private forceBody = -1;
  private readonly force = new Vector3();
  private forceShown = false;
  private readonly aim = new Vector3();
  /** The scene camera's frame (SceneDef camera.frame), or null: the default view follows the body. */
  private frame: { center: [number, number, number]; radius: number; follow: number } | null = null;
  private readonly chaseLast = new Vector3();
  private readonly chaseVelocity = new Vector3();
  private readonly chaseHeading = new Vector3(0, 0, 1);
  private readonly chaseScratch = new Vector3();

  constructor(
    private readonly host: HTMLElement,
    onContextLost: (lost: boolean) => void,
  ) {
    try {
      this.renderer = new WebGLRenderer({ antialias: true, powerPreference: 'high-performance' });
    } catch (err) {
      throw new WebGLUnavailableError(err instanceof Error ? err.message : String(err));
    }
    const r = this.renderer;
    r.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    r.outputColorSpace = SRGBColorSpace;
    r.toneMapping = ACESFilmicToneMapping;
    r.toneMappingExposure = 1.0;
    r.shadowMap.enabled = true;
    r.shadowMap.type = PCFShadowMap;
    r.domElement.classList.add('view-canvas');
    r.domElement.addEventListener('webglcontextlost', (ev) => {
      ev.preventDefault();
      onContextLost(true);
    });
    r.domElement.addEventListener('webglcontextrestored', () => {
      this.markDirty();
      onContextLost(false);
    });
    host.appendChild(r.domElement);

    this.controls = new OrbitControls(this.camera, r.domElement);
    this.controls.enableDamping = true;
    this.controls.dampingFactor = 0.12;
    this.controls.minDistance = 1.2;
    this.controls.maxDistance = 60;
    this.controls.enablePan = false; // the target is the followed body
    this.controls.addEventListener('change', () => this.markDirty());

    this.sun.castShadow = true;
    this.sun.shadow.mapSize.set(1024, 1024);
    const sc = this.sun.shadow.camera;
    sc.left = -4; sc.right = 4; sc.top = 4; sc.bottom = -4; sc.near = 0.5; sc.far = 40;
    this.sun.shadow.bias = -0.0005;
    this.sun.shadow.normalBias = 0.02;
    this.scene.add(this.sun, this.sun.target, this.hemi);

    this.sky = makeSky();
    this.scene.add(this.sky, this.splash.object, this.overlays.object, this.probeOverlays.object);
    this.scene.fog = this.airFog;
    this.scene.background = this.airBackground;

    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(host);
    this.resize();
  }

  get canvas(): HTMLCanvasElement {
    return this.renderer.domElement;
  }

  private resize(): void {
    const w = Math.max(1, this.host.clientWidth);
    const h = Math.max(1, this.host.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.markDirty();
  }

  markDirty(): void {
    this.dirty = true;
  }

  /** Builds everything a scene shows; replaces what an earlier build made. */
  build(bundle: SceneBundle): void {
    for (const o of this.world) {
      this.scene.remove(o);
      if (o instanceof Mesh) {
        (o.geometry as BufferGeometry).dispose();
        (o.material as Material).dispose();
      }
    }
    for (const f of [this.ghost, this.figure]) {
      if (!f) continue;
      this.scene.remove(...f.objects);
      f.dispose();
    }
    this.world = [];
    this.setTracks([]);
    this.setSplash(null);
    this.setOverlayTrack(null);
    this.setProbeTrack(null);
    const skins = this.onions.dispose();
    if (skins.length) this.scene.remove(...skins);
    const { scene, character } = bundle;

    for (const s of scene.statics) {
      const mat = new MeshStandardMaterial({ color: s.color, roughness: 0.85, metalness: 0 });
      let mesh: Mesh;
      if (s.shape === 'box') {
        mesh = new Mesh(new BoxGeometry(...s.size), mat);
        mesh.position.set(...s.center);
      } else if (s.shape === 'plane') {
        mesh = new Mesh(new PlaneGeometry(400, 400), mat);
        const n = this.p0.set(...s.normal);
        mesh.quaternion.setFromUnitVectors(this.p1.set(0, 0, 1), n);
        mesh.position.copy(n).multiplyScalar(s.offset);
      } else if (s.shape === 'mesh') {
        const g = new BufferGeometry();
        g.setAttribute('position', new Float32BufferAttribute(s.vertices, 3));
        g.setIndex(s.triangles);
        g.computeVertexNormals();
        mesh = new Mesh(g, mat);
        mesh.position.set(...s.center);
        // A sweep's lines (a pipe's copings, world coordinates): dark blue tubes along the lips.
        for (const [k, l] of (s.lines ?? []).entries()) {
          const points = Array.from({ length: l.length / 3 }, (_, i) => new Vector3(l[3 * i], l[3 * i + 1], l[3 * i + 2]));
          const tube = new TubeGeometry(new CatmullRomCurve3(points, false, 'centripetal'), 4 * points.length, 0.09, 6);
          const coping = new Mesh(tube, new MeshStandardMaterial({ color: COPING, roughness: 0.5, metalness: 0 }));
          coping.name = `coping:${s.name}:${k}`;
          this.add(coping);
        }
      } else {
        mesh = new Mesh(heightFieldGeometry(s.grid), mat);
        mesh.position.set(...s.center);
      }
      mesh.name = `static:${s.name}`;
      mesh.receiveShadow = true;
      mesh.castShadow = s.shape === 'box';
      this.add(mesh);
    }
    for (const s of scene.scenery) {
      const mat = new MeshStandardMaterial({
        color: s.color, roughness: 0.9, metalness: 0, transparent: s.opacity < 1, opacity: s.opacity,
      });
      const mesh = new Mesh(new BoxGeometry(...s.size), mat);
      mesh.position.set(...s.center);
      mesh.name = `scenery:${s.name}`;
      mesh.receiveShadow = true;
      mesh.castShadow = s.opacity >= 1;
      this.add(mesh);
    }
    this.surfaceY = -Infinity;
    if (scene.water) {
      const w = scene.water;
      this.surfaceY = w.surfaceY;
      // A pool's rectangle, or out to the horizon.
      const [x0, x1] = w.extent?.x ?? [-400, 400], [z0, z1] = w.extent?.z ?? [-400, 400];
      const surface = new Mesh(
        new PlaneGeometry(x1 - x0, z1 - z0),
        new MeshStandardMaterial({
          color: w.color, roughness: 0.12, metalness: 0.05, transparent: true, opacity: 0.62, side: DoubleSide,
          depthWrite: false, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
        }),
      );
      surface.rotation.x = -Math.PI / 2;
      surface.position.set((x0 + x1) / 2, w.surfaceY, (z0 + z1) / 2);
      surface.name = 'water';
      surface.renderOrder = 2;
      this.add(surface);
      this.waterFog.color.set(w.color).multiplyScalar(0.55);
      this.waterBackground.set(w.color).multiplyScalar(0.45);
    }

    this.character = character;
    this.figure = new Figure(character, 'segment');
    this.scene.add(...this.figure.objects);
    this.ghost = new Figure(character, 'ghost', { material: this.ghostMaterial, geometry: this.figure.skin.geometry });
    this.ghost.skin.renderOrder = 3;
    this.ghost.visible = false;
    this.scene.add(...this.ghost.objects);
    this.ghostShown = false;

    this.followIndex = Math.max(0, character.bodies.findIndex((b) => b.name === scene.camera.follow));
    this.sceneOffset.set(...scene.camera.offset);
    this.sceneChase = scene.camera.chase ?? 0;
    this.frame = scene.camera.frame ?? null;
    this.lag = scene.camera.lag;
    this.setView(this.view);
    this.forceBody = scene.stabilizer?.kind === 'lean' ? character.bodies.findIndex((b) => b.name === scene.stabilizer!.body) : -1;
    this.forceArrow.name = 'stabilizer-force';
    this.forceArrow.visible = false;
    this.forceShown = false;
    if (!this.forceArrow.parent) this.scene.add(this.forceArrow);
    this.chaseVelocity.set(0, 0, 0);
    this.chaseHeading.set(0, 0, 1);
    this.camera.fov = scene.camera.fov;
    this.camera.updateProjectionMatrix();
    this.placed = false;
    this.posed = false;
    this.markDirty();
    const build = ++this.builds;
    this.compiling = true;
    // Compile the scene's shaders in the background where the browser can (KHR_parallel_shader_compile),
    // and draw once they are ready, or after COMPILE_WAIT_MS whatever happens. Without the extension
    // (software GL) the first draw waits for them; splitting that wait into a task per shader was
    // measured and made Lighthouse's blocking time longer (each piece still far over 50 ms).
    void Promise.race([this.renderer.compileAsync(this.scene, this.camera), new Promise((r) => setTimeout(r, COMPILE_WAIT_MS))]).then(() => {
      if (build !== this.builds) return;
      this.compiling = false;
      this.markDirty();
    });
  }

  /** The take's tracks, drawn as segments just above the snow (up to the playhead: showTracksUntil). */
  setTracks(tracks: readonly EdgeTrack[]): void {
    if (!this.tracks.parent) {
      this.tracks.name = 'tracks';
      this.scene.add(this.tracks);
    }
    let n = 0;
    for (const t of tracks) n += Math.max(0, t.points.length / 3 - 1);
    const pos = new Float32Array(n * 6);
    // Each segment's end time; the tracks come in time order, so the times rise.
    this.trackTimes = new Float32Array(n);
    let at = 0;
    for (const { points: l, start, every } of tracks)
      for (let i = 3; i < l.length; i += 3) {
        for (let k = 0; k < 6; k++) pos[6 * at + k] = l[i - 3 + k]; // from point i/3 - 1 to point i/3
        pos[6 * at + 1] += TRACK_LIFT;
        pos[6 * at + 4] += TRACK_LIFT;
        this.trackTimes[at++] = start + (i / 3) * every;
      }
    this.tracks.geometry.dispose();
    this.tracks.geometry = new BufferGeometry();
    this.tracks.geometry.setAttribute('position', new Float32BufferAttribute(pos, 3));
    this.tracks.userData.segments = n;
    this.tracksShown = -1;
    this.markDirty();
  }

  /** The take's entry into the water, drawn as a splash from its time on (null: none). */
  setSplash(splash: Splash | null): void {
    this.splash.set(splash);
    this.markDirty();
  }

  /** What the physics overlays draw for this take (null: none yet). */
  setOverlayTrack(track: OverlayTrack | null): void {
    this.overlayTrack = track;
    this.overlays.setTrack(track);
    this.onions.hide();
    this.markDirty();
  }

  /** Which overlays are on. Off, they cost nothing a frame. */
  setOverlayFlags(flags: OverlayFlags): void {
    this.overlayFlags = flags;
    this.overlays.setFlags(flags);
    if (flags.onion && !this.onions.built && this.figure && this.character) this.scene.add(...this.onions.build(this.character, this.figure));
    this.onions.hide();
    this.markDirty();
  }

  /** The take's probe track (contacts, balance, edge, stabilizer; null: none yet). */
  setProbeTrack(track: ProbeTrack | null): void {
    this.probeOverlays.setTrack(track);
    this.markDirty();
  }

  /** Which of the probe's overlays are on. Off, they cost nothing a frame. */
  setProbeFlags(flags: ProbeFlags): void {
    this.probeOverlays.setFlags(flags);
    this.markDirty();
  }

  /** The edge angle at take time t (degrees; NaN: no edge model, or no probe track yet). */
  edgeAt(t: number): number {
    return this.probeOverlays.edgeAt(t);
  }

  get overlayState(): { flags: OverlayFlags; comPoints: number; parabola: boolean; momentum: number; onions: number; contacts: number; balance: boolean; stabilizer: number; probed: boolean } {
    return { flags: this.overlayFlags, ...this.overlays.state, onions: this.onions.shown, ...this.probeOverlays.state, probed: this.probeOverlays.hasTrack };
  }

  /** Draws the take's marks as they are at simulated time t: the tracks laid down by then, the splash, the overlays. */
  showMarksAt(t: number): void {
    if (this.splash.showAt(t)) this.markDirty();
    if (this.overlays.showAt(t)) this.markDirty();
    if (this.probeOverlays.showAt(t)) this.markDirty();
    if (this.overlayFlags.onion && this.overlayTrack && this.onions.showAt(this.overlayTrack, t)) this.markDirty();
    const times = this.trackTimes;
    let lo = 0, hi = times.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= t + 1e-6) lo = mid + 1;
      else hi = mid;
    }
    if (lo === this.tracksShown) return;
    this.tracksShown = lo;
    this.tracks.geometry.setDrawRange(0, 2 * lo);
    this.tracks.userData.shown = lo;
    this.markDirty();
  }

  private add(mesh: Mesh): void {
    this.world.push(mesh);
    this.scene.add(mesh);
  }

  /** One object per character body, in body order: the figure's bones, posed from the frames. */
  get segments(): readonly Bone[] {
    return this.figure?.bones ?? [];
  }

  /** Poses the character between two frames: alpha 0 shows `prev`, 1 shows `curr`. */
  setPoses(prev: Float32Array, curr: Float32Array, alpha: number): void {
    this.figure?.pose(prev, curr, alpha);
    // The first poses of a scene put the camera in place at once: it does not glide there from the
    // zero pose (drawing every frame on the way).
    if (!this.posed) this.placed = false;
    this.posed = true;
    this.dirty = true;
  }

  /** Poses the ghost like setPoses, shifted by ghostOffset. */
  setGhostPoses(prev: Float32Array, curr: Float32Array, alpha: number): void {
    this.ghost?.pose(prev, curr, alpha, this.ghostOffset);
    this.dirty = true;
  }

  setGhostVisible(visible: boolean): void {
    if (visible === this.ghostShown) return;
    this.ghostShown = visible;
    if (this.ghost) this.ghost.visible = visible;
    this.dirty = true;
  }

  get ghostVisible(): boolean {
    return this.ghostShown;
  }

  /** Where a ghost body's centre appears (see project). */
  projectGhost(bodyIndex: number): ScreenPoint {
    const m = this.ghost?.bones[bodyIndex];
    if (!m || !this.ghostShown) return { x: NaN, y: NaN, visible: false };
    const v = this.projected.copy(m.position).project(this.camera);
    const rect = this.canvas.getBoundingClientRect();
    return { x: ((v.x + 1) / 2) * rect.width, y: ((1 - v.y) / 2) * rect.height, visible: v.z > -1 && v.z < 1 && Math.abs(v.x) <= 1 && Math.abs(v.y) <= 1 };
  }

  /**
   * The chase camera: behind the body along its heading (its velocity over the snow, smoothed over
   * half a second so a wobble does not swing the view), at the scene's offset in that frame, looking
   * `chase` seconds of travel ahead. It replaces the orbit while the scene asks for it.
   */
  private chaseFollow(body: Vector3, dt: number): void {
    if (!this.placed) {
      this.chaseLast.copy(body);
      this.target.copy(body);
    }
    if (dt > 0) {
      this.chaseScratch.subVectors(body, this.chaseLast).divideScalar(dt);
      // A teleport (a seek, a restart) is not a velocity.
      if (this.chaseScratch.lengthSq() < 60 * 60) this.chaseVelocity.lerp(this.chaseScratch, 1 - Math.exp(-dt / 0.5));
      this.chaseLast.copy(body);
    }
    const vx = this.chaseVelocity.x, vz = this.chaseVelocity.z;
    const speed = Math.hypot(vx, vz);
    if (speed > 0.5) this.chaseHeading.set(vx / speed, 0, vz / speed);
    const h = this.chaseHeading;
    // Right of the heading (x), up (y), along it (z): the scene's offset in the rider's frame.
    const o = this.offset;
    this.chaseScratch.set(body.x + o.z * h.x - o.x * h.z, body.y + o.y, body.z + o.z * h.z + o.x * h.x);
    const k = this.lag > 0 && this.placed ? 1 - Math.exp(-dt / this.lag) : 1;
    this.camera.position.lerp(this.chaseScratch, k);
    this.target.copy(body).addScaledVector(this.chaseVelocity, Math.min(this.chase, 1.5));
    this.controls.target.copy(this.target);
    this.placed = true;
    this.dirty = true;
    this.sun.target.position.copy(body);
    this.sun.position.set(body.x + 6, body.y + 12, body.z + 4);
  }

  /**
   * The stabilizer's force this frame (N, world), drawn as an arrow from its body at 1 m per 250 N,
   * or null: none acts (in the air, off, or a replay, which keeps no forces).
   */
  setForce(force: readonly number[] | null): void {
    const on = force !== null && this.forceBody >= 0 && Math.hypot(force[0], force[1], force[2]) > 1;
    if (on) this.force.set(force[0], force[1], force[2]);
    if (on || this.forceShown) this.dirty = true;
    this.forceShown = on;
  }

  private placeForceArrow(): void {
    const body = this.forceBody >= 0 ? this.segments[this.forceBody] : undefined;
    this.forceArrow.visible = this.forceShown && !!body;
    if (!this.forceArrow.visible || !body) return;
    const length = this.force.length() / 250;
    this.forceArrow.position.copy(body.position);
    this.forceArrow.setDirection(this.chaseScratch.copy(this.force).divideScalar(this.force.length()));
    this.forceArrow.setLength(Math.max(0.05, length), Math.min(0.18, 0.4 * length), Math.min(0.1, 0.25 * length));
  }

  /**
   * A camera preset, at the scene offset's distance from the followed body: 'default' is the
   * scene's own camera (its offset, or its chase camera); 'side' looks across the direction of
   * travel from the scene camera's side, in the world's axes; 'front' comes round a quarter turn to
   * face the athlete; 'top' looks down from above and behind. Each puts the camera back at its
   * place; orbiting then moves it freely.
   */
  setView(view: CameraView): void {
    this.view = view;
    const o = this.sceneOffset, d = o.length();
    this.chase = view === 'default' ? this.sceneChase : 0;
    if (view === 'default' || view === 'side') this.offset.copy(o);
    else if (view === 'front') this.offset.set(-o.z, o.y, o.x); // a quarter turn about world up
    else this.offset.set(0, 0.9 * d, -0.45 * d);
    // A chase offset is behind the body (-z); in the world's axes 'side' stands to its side instead.
    if (view === 'side' && this.sceneChase > 0) this.offset.set(d, 0.35 * d, 0);
    this.recenter();
  }

  /** Following on: the camera moves with the body; off: it stays where it is (orbit around that point). */
  setFollowing(on: boolean): void {
    this.following = on;
    this.markDirty();
  }

  /** Puts the camera back at the scene's offset from the followed body. */
  recenter(): void {
    this.placed = false;
    this.markDirty();
  }

  /** Draws the scene if anything changed since the last draw; returns whether it drew. */
  render(): boolean {
    const follow = this.segments[this.followIndex];
    const now = performance.now();
    const dt = Math.min(0.1, (now - this.lastRender) / 1000);
    this.lastRender = now;
    if (follow && !this.following && this.placed) {
      // Not following: the camera and its orbit centre stay where they are.
    } else if (follow && this.chase > 0) this.chaseFollow(follow.position, dt);
    else if (follow) {
      // The scene's frame (default view): aim part of the way from its centre toward the body.
      const framed = this.frame !== null && this.view === 'default';
      const goal = framed ? this.aim.fromArray(this.frame!.center).lerp(follow.position, this.frame!.follow) : follow.position;
      if (!this.placed || this.lag === 0) this.target.copy(goal);
      else {
        // Catch up with the body by 1 - e^(-dt/lag) of the way each frame (frame-rate independent),
        // and keep drawing until the camera has arrived.
        this.target.lerp(goal, 1 - Math.exp(-dt / this.lag));
        if (this.target.distanceToSquared(goal) > 1e-6) this.dirty = true;
      }
      if (!this.placed) {
        this.camera.position.copy(this.target).add(this.offset);
        if (framed) {
          // Far enough back along the offset to hold the frame's sphere in the narrower of the two fields of view.
          const half = Math.min(this.camera.fov, 2 * Math.atan(Math.tan((this.camera.fov * Math.PI) / 360) * this.camera.aspect) * (180 / Math.PI)) / 2;
          const distance = Math.max(this.offset.length(), this.frame!.radius / Math.sin((half * Math.PI) / 180));
          this.camera.position.copy(this.target).addScaledVector(this.offset, distance / this.offset.length());
        }
        this.controls.target.copy(this.target);
        this.placed = true;
      } else {
        // Orbiting keeps following: move the camera with the target, keep the user's orbit.
        this.delta.subVectors(this.target, this.controls.target);
        this.camera.position.add(this.delta);
        this.controls.target.copy(this.target);
      }
      this.sun.target.position.copy(this.target);
      this.sun.position.set(this.target.x + 6, this.target.y + 12, this.target.z + 4);
    }
    if (this.controls.update()) this.dirty = true;
    if (!this.dirty || this.compiling) return false;
    this.dirty = false;
    const under = this.camera.position.y < this.surfaceY;
    this.scene.fog = under ? this.waterFog : this.airFog;
    this.scene.background = under ? this.waterBackground : this.airBackground;
    this.sky.visible = !under;
    this.sky.position.copy(this.camera.position);
    this.placeForceArrow();
    this.renderer.render(this.scene, this.camera);
    this.afterRender?.();
    this.framesRendered++;
    return true;
  }

  /** Where a body's centre appears, in CSS pixels from the canvas's top-left corner. */
  project(bodyIndex: number): ScreenPoint {
    const m = this.segments[bodyIndex];
    if (!m) return { x: NaN, y: NaN, visible: false };
    const v = this.projected.copy(m.position).project(this.camera);
    const rect = this.canvas.getBoundingClientRect();
    return {
      x: ((v.x + 1) / 2) * rect.width,
      y: ((1 - v.y) / 2) * rect.height,
      visible: v.z > -1 && v.z < 1 && Math.abs(v.x) <= 1 && Math.abs(v.y) <= 1,
    };
  }

  dispose(): void {
    this.resizeObserver.disconnect();
    this.controls.dispose();
    this.renderer.dispose();
  }
}

function makeSky(): Mesh {
  const mat = new ShaderMaterial({
    side: BackSide,
    depthWrite: false,
    fog: false,
    uniforms: { top: { value: new Color(SKY_TOP) }, horizon: { value: new Color(SKY_HORIZON) } },
    vertexShader: /* glsl */ `
      varying vec3 vDir;
      void main() {
        vDir = normalize(position);
        gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
      }`,
    fragmentShader: /* glsl */ `
      uniform vec3 top;
      uniform vec3 horizon;
      varying vec3 vDir;
      void main() {
        float h = clamp(vDir.y, 0.0, 1.0);
        gl_FragColor = vec4(mix(horizon, top, pow(h, 0.6)), 1.0);
        #include <colorspace_fragment>
      }`,
  });
  const sky = new Mesh(new SphereGeometry(900, 32, 16), mat);
  sky.name = 'sky';
  sky.renderOrder = -1;
  sky.frustumCulled = false;
  return sky;
}

/** The surface of a height field as the core collides with it: one vertex per sample, two
 *  triangles per cell, in the grid's own frame (centred, heights along +Y). */
export function heightFieldGeometry(g: HeightGrid): BufferGeometry {
  const positions = new Float32Array(g.columns * g.rows * 3);
  for (let r = 0; r < g.rows; r++)
    for (let c = 0; c < g.columns; c++) {
      const i = r * g.columns + c;
      positions[3 * i] = -g.width / 2 + (c * g.width) / (g.columns - 1);
      positions[3 * i + 1] = g.heights[i];
      positions[3 * i + 2] = -g.depth / 2 + (r * g.depth) / (g.rows - 1);
    }
  const index: number[] = [];
  for (let r = 0; r + 1 < g.rows; r++)
    for (let c = 0; c + 1 < g.columns; c++) {
      const a = r * g.columns + c, b = a + 1, d = a + g.columns, e = d + 1;
      index.push(a, d, b, b, d, e); // counter-clockwise seen from above: the lit side is up
    }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
  geometry.setIndex(index);
  geometry.computeVertexNormals();
  return geometry;
}
