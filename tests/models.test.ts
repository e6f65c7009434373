// Every shipped model file validates, and broken ones are rejected with a message that names the
// file, the field and what is wrong.
import { describe, expect, it } from 'vitest';
import { loadIndex, loadSceneBundle, type ModelReader } from '../web/src/model/bundle';
import { parseCharacter } from '../web/src/model/character';
import { ModelError } from '../web/src/model/check';
import { checkMotionActions, parseMotion, serializeMotion } from '../web/src/model/motion';
import { parsePalette, resolveAction } from '../web/src/model/palette';
import { parseScene } from '../web/src/model/scene';
import { nodeReader } from '../web/src/model/nodeReader';
import { readModel, RAD } from './helpers';

const CHARACTER = 'characters/diver.json';
const SCENE = 'scenes/platform-5m.json';
const PALETTE = 'palettes/diving.json';

/** The file's JSON with one edit applied. */
function edited(path: string, edit: (doc: any) => void): string {
  const doc = JSON.parse(readModel(path));
  edit(doc);
  return JSON.stringify(doc);
}

function rejection(fn: () => unknown): string {
  try {
    fn();
  } catch (e) {
    expect(e).toBeInstanceOf(ModelError);
    return (e as Error).message;
  }
  throw new Error('expected the file to be rejected');
}

describe('shipped models', () => {
  it('every scene in the index loads with its character and palette', async () => {
    const index = await loadIndex(nodeReader);
    expect(index.scenes.length).toBeGreaterThan(0);
    for (const s of index.scenes) {
      const bundle = await loadSceneBundle(nodeReader, s.id, index);
      expect(bundle.scene.id).toBe(s.id);
    }
  });

  it('every listed motion parses and uses only its palette\'s buttons', async () => {
    const index = await loadIndex(nodeReader);
    expect(index.motions.length).toBeGreaterThan(0);
    for (const m of index.motions) {
      const motion = parseMotion(m.file, await nodeReader(m.file));
      expect(motion.scene).toBe(m.scene);
      const bundle = await loadSceneBundle(nodeReader, motion.scene, index);
      expect(() => checkMotionActions(m.file, motion, bundle.palette)).not.toThrow();
    }
  });

  it('the diver has 13 links and 32 degrees of freedom (26 actuated) with the paper\'s joint types', () => {
    const c = parseCharacter(CHARACTER, readModel(CHARACTER));
    expect(c.bodies.map((b) => b.name).sort()).toEqual(
      ['foot_l', 'foot_r', 'forearm_l', 'forearm_r', 'head', 'pelvis', 'shank_l', 'shank_r', 'thigh_l', 'thigh_r', 'torso', 'upper_arm_l', 'upper_arm_r'].sort(),
    );
    expect(6 + c.dofs.length).toBe(32);
    const type = (n: string) => c.joints.find((j) => j.name === n)!.type;
    for (const n of ['waist', 'neck', 'shoulder_l', 'shoulder_r', 'hip_l', 'hip_r']) expect(type(n)).toBe('ball');
    for (const n of ['elbow_l', 'elbow_r', 'knee_l', 'knee_r']) expect(type(n)).toBe('hinge');
    for (const n of ['ankle_l', 'ankle_r']) expect(type(n)).toBe('universal');
    expect(c.bodies.reduce((s, b) => s + b.mass, 0)).toBeCloseTo(65, 0);
  });

  it('the diving palette has exactly the paper\'s 12 buttons with Table 1\'s parameters', async () => {
    const { palette } = await loadSceneBundle(nodeReader, 'platform-5m');
    const table: [string, string, string][] = [
      ['stand forward', 'target c.o.m. position', 'arm position'],
      ['stand backward', 'target c.o.m. position', 'arm position'],
      ['crouch forward', 'target c.o.m. position', 'height of crouch'],
      ['crouch backward', 'target c.o.m. position', 'height of crouch'],
      ['takeoff forward', 'waist bend', 'jump height'],
      ['takeoff backward', 'waist bend', 'jump height'],
      ['pike', '–', 'time to reach pose'],
      ['open pike', 'target pike angle', 'time to reach pose'],
      ['tuck', '–', 'time to reach pose'],
      ['twist', '–', 'time to reach pose'],
      ['lateral extend', 'waist bend', 'time to reach pose'],
      ['straight extend', 'waist bend', 'time to reach pose'],
    ];
    expect(palette.actions.map((a) => [a.label, a.x.label, a.y.label])).toEqual(table);
  });

  it('maps a press position linearly onto the action\'s parameters', async () => {
    const { palette, character } = await loadSceneBundle(nodeReader, 'platform-5m');
    const openPike = palette.action('open-pike')!;
    const lo = resolveAction(openPike, 0, 0, character);
    const hi = resolveAction(openPike, 1, 1, character);
    const mid = resolveAction(openPike, 0.5, 0.5, character);
    const hip = character.dofIndex('hip_l.flex');
    expect(mid.targets[hip]).toBeCloseTo((lo.targets[hip] + hi.targets[hip]) / 2, 12);
    expect(hi.targets[hip]).toBeGreaterThan(lo.targets[hip] + 45 * RAD);
    expect(mid.duration).toBeCloseTo((lo.duration + hi.duration) / 2, 12);
    expect(hi.duration).toBeGreaterThan(lo.duration);
    // A pose leaves the dofs it does not name at their current targets.
    expect(Number.isNaN(lo.targets[character.dofIndex('neck.twist')])).toBe(true);
  });
});

describe('broken model files', () => {
  it('names a misspelt field and suggests the right one', () => {
    const text = edited(CHARACTER, (d) => {
      d.bodies[2].masss = d.bodies[2].mass;
      delete d.bodies[2].mass;
    });
    expect(rejection(() => parseCharacter(CHARACTER, text))).toBe(
      'characters/diver.json: bodies[2]: unknown field "masss" (did you mean "mass"?)',
    );
  });

  it('names a joint range whose low end is above its high end', () => {
    const text = edited(CHARACTER, (d) => (d.joints[6].dofs[0].range = [40, 10]));
    expect(rejection(() => parseCharacter(CHARACTER, text))).toBe('characters/diver.json: joints[6].dofs[0].range: lo (40) is above hi (10)');
  });

  it('names a joint that refers to a body that does not exist', () => {
    const text = edited(CHARACTER, (d) => (d.joints[0].child = 'torsoo'));
    expect(rejection(() => parseCharacter(CHARACTER, text))).toMatch(/^characters\/diver\.json: joints\[0\]\.child: no body named "torsoo"/);
  });

  it('rejects a non-positive mass, impossible inertia, a wrong dof count and a bad axis', () => {
    expect(rejection(() => parseCharacter(CHARACTER, edited(CHARACTER, (d) => (d.bodies[0].mass = 0))))).toBe(
      'characters/diver.json: bodies[0].mass: must be positive, got 0',
    );
    expect(rejection(() => parseCharacter(CHARACTER, edited(CHARACTER, (d) => (d.bodies[0].inertia = [1, 0.1, 0.1]))))).toMatch(/bodies\[0\]\.inertia: moments break the triangle inequality/);
    expect(rejection(() => parseCharacter(CHARACTER, edited(CHARACTER, (d) => d.joints[0].dofs.pop())))).toBe(
      'characters/diver.json: joints[0].dofs: a ball joint has 3 dofs, got 2',
    );
    expect(rejection(() => parseCharacter(CHARACTER, edited(CHARACTER, (d) => (d.joints[0].dofs[0].axis = [1, 1, 0]))))).toMatch(/joints\[0\]\.dofs\[0\]\.axis: must be a body axis/);
  });

  it('rejects a file of the wrong kind, a future version and broken JSON', () => {
    expect(rejection(() => parseCharacter(CHARACTER, readModel(SCENE)))).toMatch(/^characters\/diver\.json: format: expected "airtime-character", got the string "airtime-scene"/);
    expect(rejection(() => parseScene(SCENE, edited(SCENE, (d) => (d.version = 2))))).toBe(
      'scenes/platform-5m.json: version: version 2 is not supported (this build reads version 1)',
    );
    expect(rejection(() => parseScene(SCENE, '{"format": "airtime-scene",'))).toMatch(/^scenes\/platform-5m\.json: not valid JSON/);
  });

  it('rejects a scene with a bad time step or a placement that does not exist', () => {
    expect(rejection(() => parseScene(SCENE, edited(SCENE, (d) => (d.physics.dt = 0.5))))).toBe('scenes/platform-5m.json: physics.dt: 0.5 is outside [0.00001, 0.01]');
    expect(rejection(() => parseScene(SCENE, edited(SCENE, (d) => (d.defaultPlacement = 'sideways'))))).toBe(
      'scenes/platform-5m.json: defaultPlacement: no placement named "sideways"',
    );
  });

  it('rejects a palette pose on a dof the character does not have', () => {
    const character = parseCharacter(CHARACTER, readModel(CHARACTER));
    const text = edited(PALETTE, (d) => (d.actions[6].pose['hip_l.flexx'] = 10));
    expect(rejection(() => parsePalette(PALETTE, text, character))).toBe(
      'palettes/diving.json: actions[6].pose.hip_l.flexx: no dof "hip_l.flexx" in character "diver"',
    );
  });

  it('names the variant a static, a shape or a friction was meant to be, and what is wrong with it', () => {
    const AERIALS = 'scenes/aerials-site.json';
    const scene = (edit: (d: any) => void) => rejection(() => parseScene(AERIALS, edited(AERIALS, edit)));
    expect(scene((d) => (d.statics[1].shape = 'cylinder'))).toBe(
      'scenes/aerials-site.json: statics[1].shape: "cylinder" is not one of "box", "plane", "heightfield", "profile", "mesh", "sweep"',
    );
    expect(scene((d) => (d.statics[0].profile.segments[0].slope = 95))).toBe('scenes/aerials-site.json: statics[0].profile.segments[0].slope: 95 is outside [-89, 89]');
    expect(scene((d) => (d.statics[0].color = 'white'))).toBe('scenes/aerials-site.json: statics[0].color: expected a colour like "#3a7bd5", got the string "white"');
    expect(scene((d) => (d.contactMaterials[0].friction = { along: 0.04, acros: 0.8 }))).toBe(
      'scenes/aerials-site.json: contactMaterials[0].friction: unknown field "acros" (did you mean "across"?)',
    );
    expect(scene((d) => (d.contactMaterials[1].friction = 'low'))).toBe('scenes/aerials-site.json: contactMaterials[1].friction: expected a number or an object, got the string "low"');
    expect(scene((d) => (d.placements = {}))).toBe('scenes/aerials-site.json: placements: needs at least one placement, got 0');
    expect(rejection(() => parseCharacter(CHARACTER, edited(CHARACTER, (d) => (d.bodies[0].shape = { type: 'sphere', radius: 0.1, length: 0.2 }))))).toBe(
      'characters/diver.json: bodies[0].shape: unknown field "length"',
    );
    const character = parseCharacter(CHARACTER, readModel(CHARACTER));
    expect(rejection(() => parsePalette(PALETTE, edited(PALETTE, (d) => (d.actions[0].x.effects[0] = { kind: 'duration', range: [0, 11] })), character))).toBe(
      'palettes/diving.json: actions[0].x.effects[0].range[1]: 11 is outside [0, 10]',
    );
  });

  it('reports which file of a scene is broken when loading the bundle', async () => {
    const reader: ModelReader = async (path) =>
      path === PALETTE ? edited(PALETTE, (d) => (d.actions[0].x.effects[0].kind = 'teleport')) : nodeReader(path);
    await expect(loadSceneBundle(reader, 'platform-5m')).rejects.toThrow(
      'palettes/diving.json: actions[0].x.effects[0].kind: "teleport" is not one of "duration", "balance", "dofs", "gainScale"',
    );
  });
});

describe('motion files', () => {
  const good = readModel('motions/dive-101b.json');

  it('round-trip through serializeMotion', () => {
    const m = parseMotion('a.json', good);
    expect(parseMotion('b.json', serializeMotion(m))).toEqual(m);
  });

  it('reject events out of order, parameters outside [0,1] and unknown buttons', async () => {
    const bad = (edit: (d: any) => void) => {
      const d = JSON.parse(good);
      edit(d);
      return JSON.stringify(d);
    };
    expect(rejection(() => parseMotion('m.json', bad((d) => (d.events[2].t = 0.1))))).toMatch(/^m\.json: events\[2\]\.t: events must be in time order/);
    expect(rejection(() => parseMotion('m.json', bad((d) => (d.events[1].x = 1.5))))).toBe('m.json: events[1].x: 1.5 is outside [0, 1]');
    const { palette } = await loadSceneBundle(nodeReader, 'platform-5m');
    const m = parseMotion('m.json', bad((d) => (d.events[1].action = 'moonwalk')));
    expect(rejection(() => checkMotionActions('m.json', m, palette))).toMatch(/^m\.json: events\[1\]\.action: "moonwalk" is not a button of the diving palette/);
    expect(rejection(() => parseMotion('m.json', 'x'.repeat(300_000)))).toMatch(/larger than 256 KiB/);
  });
});

describe('a triangle mesh static', () => {
  const scene = (...statics: unknown[]) => JSON.stringify({
    format: 'airtime-scene', version: 1, id: 's', name: 's', sport: 'diving', character: 'c', palette: 'p',
    physics: { dt: 0.002, gravity: -9.81, contactErp: 0.2, contactCfm: 1e-5, jointErp: 0.6, maxSpeed: 60, solverIterations: 20 },
    duration: 5, placements: { start: { position: [0, 0, 0], yaw: 0 } }, defaultPlacement: 'start',
    statics, camera: { follow: 'b', offset: [3, 1, 0] },
  });
  // A 2 m square at y = 0, its two triangles counter-clockwise seen from above (+Y).
  const square = { shape: 'mesh', vertices: [[-1, 0, -1], [-1, 0, 1], [1, 0, 1], [1, 0, -1]], triangles: [[0, 1, 2], [0, 2, 3]] };
  const message = (text: string) => rejection(() => parseScene('s.json', text));

  it('parses into flat vertex and index lists, with its defaults filled in', () => {
    const [s] = parseScene('s.json', scene(square)).statics;
    expect(s).toEqual({
      shape: 'mesh', name: 'mesh', friction: 1, surface: undefined, color: '#9aa4ad', center: [0, 0, 0],
      vertices: [-1, 0, -1, -1, 0, 1, 1, 0, 1, 1, 0, -1], triangles: [0, 1, 2, 0, 2, 3],
    });
    const [named] = parseScene('s.json', scene({ ...square, name: 'kicker', center: [0, 2, 5], friction: 0.3, surface: 'snow', color: '#eef3f8' })).statics;
    expect(named).toMatchObject({ shape: 'mesh', name: 'kicker', center: [0, 2, 5], friction: 0.3, surface: 'snow', color: '#eef3f8' });
  });

  it('refuses an index out of range, a repeated vertex and a negative index, naming the triangle', () => {
    expect(message(scene({ ...square, triangles: [[0, 1, 2], [0, 2, 4]] }))).toBe(
      's.json: statics[0].triangles[1]: vertex index 4 is out of range: the mesh has 4 vertices (0 to 3)',
    );
    expect(message(scene(square, { ...square, triangles: [[0, 1, 2], [3, 2, 3]] }))).toBe(
      's.json: statics[1].triangles[1]: a triangle needs three different vertices, got [3, 2, 3]',
    );
    expect(message(scene({ ...square, triangles: [[0, -1, 2]] }))).toBe('s.json: statics[0].triangles[0][1]: -1 is outside [0, Infinity]');
  });

  it('refuses unknown fields, a vertex that is not [x, y, z] and more than 4096 vertices or 8192 triangles', () => {
    expect(message(scene({ ...square, normals: [] }))).toBe('s.json: statics[0]: unknown field "normals"');
    expect(message(scene({ ...square, vertices: [...square.vertices.slice(0, 3), [1, 0]] }))).toBe('s.json: statics[0].vertices[3]: expected at least 3 entries, got 2');
    const many = Array.from({ length: 4097 }, (_, i) => [i, 0, 0]);
    expect(message(scene({ ...square, vertices: many }))).toBe('s.json: statics[0].vertices: expected at most 4096 entries, got 4097');
    const triangles = Array.from({ length: 8193 }, () => [0, 1, 2]);
    expect(message(scene({ ...square, triangles }))).toBe('s.json: statics[0].triangles: expected at most 8192 entries, got 8193');
  });
});
