// The skier on the aerials site, simulated in Node on the real .wasm: the site, character and
// palette load as data; a straight run down the in-run matches a point-mass integration with the
// snow's friction and the air drag of the skier's own segments; a jump off the big kicker keeps
// angular momentum in a vacuum, skis included, and the skis carry a good share of the inertia.
import { describe, expect, it } from 'vitest';
import { auditFlight, momentumOf } from '../web/src/analysis/flightAudit';
import { rotate } from '../web/src/analysis/geometry';
import { loadIndex, loadSceneBundle, type SceneBundle } from '../web/src/model/bundle';
import type { Motion } from '../web/src/model/motion';
import { nodeReader } from '../web/src/model/nodeReader';
import { optimizeMotion } from '../web/src/cli/main';
import { durationSteps, runMotion } from '../web/src/sim/runMotion';
import { Take } from '../web/src/sim/Take';
import { resolveAction } from '../web/src/model/palette';
import { judgeRun, judgeTake } from '../web/src/sports';
import type { AerialsVerdict } from '../web/src/sports/aerials/aerialsJudge';
import { loadMotion, newCore } from './helpers';

const G = 9.81;
const SLOPE = 25 * Math.PI / 180;
const motion = (events: Motion['events'], duration: number): Motion => ({ format: 'airtime-motion', version: 1, scene: 'aerials-site', name: 'test', events, duration } as Motion);
const JUMP = motion([
  { t: 0, action: 'start-big', x: 1, y: 0.2 },
  { t: 6.6, action: 'crouch-backward', x: 0.3, y: 0.3 },
  { t: 7.1, action: 'takeoff-backward', x: 0.5, y: 0.2 },
], 11);

describe('the aerials site', async () => {
  const bundle = await loadSceneBundle(nodeReader, 'aerials-site');
  const c = bundle.character;

  it('is a skier of 15 bodies and 22 joint dofs (28 with the free root) with the 14 buttons of Table 2', () => {
    expect(c.bodies.map((b) => b.name)).toContain('ski_l');
    expect(c.bodies).toHaveLength(15);
    expect(c.dofs).toHaveLength(22);
    expect(c.dofs.some((d) => d.id.startsWith('ankle'))).toBe(false); // locked in the boots
    expect(bundle.palette.actions.map((a) => a.label)).toEqual([
      'start big', 'start small', 'crouch forward', 'crouch backward', 'take-off forward', 'take-off backward',
      'take-off twist forward', 'take-off twist backward', 'pike', 'tuck', 'layout', 'twist', 'landing', 'finish',
    ]);
  });

  it('untwists the waist with landing and finish: a twisting take-off\'s waist twist is undone before the skis come down', async () => {
    const waist = c.dofIndex('waist.twist');
    const twistAt = (id: string, x: number) => resolveAction(bundle.palette.action(id)!, x, 0.5, c).targets[waist] * 180 / Math.PI;
    expect(Math.abs(twistAt('takeoff-twist-forward', 0.9))).toBeGreaterThan(30);
    for (const id of ['landing', 'finish']) for (const x of [0, 0.5, 1]) expect(twistAt(id, x)).toBe(0);
    // In the core: a twisting front take-off, then landing; by touchdown the waist is back near 0.
    const core = await newCore(bundle);
    const presses: Motion['events'] = [
      { t: 0, action: 'start-big', x: 0.99, y: 0.06 }, { t: 6.388, action: 'crouch-forward', x: 1, y: 0.6 },
      { t: 7.134, action: 'takeoff-twist-forward', x: 0.9, y: 0.42 }, { t: 9.4, action: 'landing', x: 0.35, y: 0.1 },
    ];
    const v = judgeRun(bundle, runMotion(core, motion(presses, 11), { trajectory: true })) as AerialsVerdict;
    expect(v.touchdownTime! - v.takeoffTime).toBeGreaterThan(2);
    const angles = new Float64Array(c.dofs.length);
    const waistAt = (t: number) => {
      runMotion(core, motion(presses, t));
      core.readDofs(angles);
      return (angles[waist] * 180) / Math.PI;
    };
    expect(Math.abs(waistAt(9.3))).toBeGreaterThan(20); // in the air, still twisted
    expect(Math.abs(waistAt(v.touchdownTime! - 0.01))).toBeLessThan(5);
  });

  it('runs the skier down the in-run standing, at the speed friction and its own air drag allow', async () => {
    const core = await newCore(bundle);
    const result = runMotion(core, motion([{ t: 0, action: 'start-big', x: 1, y: 0.2 }], 5.5), { trajectory: true });
    const frames = result.trajectory!;
    const mass = c.bodies.reduce((m, b) => m + b.mass, 0);
    // The pose's C_dA along the flow, from the segments' shapes and drag coefficients (cross-flow:
    // across the axis cdN 2r x length sin^3, along it cdA pi r^2 cos^3), read from a mid-run frame.
    const mid = frames[300].bodies.flat();
    const down: [number, number, number] = [0, -Math.sin(SLOPE), Math.cos(SLOPE)];
    let cda = 0;
    c.bodies.forEach((b, i) => {
      const s = b.shape;
      const [r, len, axis] = s.type === 'capsule' ? [s.radius, s.length + 2 * s.radius, [0, 1, 0]]
        : s.type === 'sphere' ? [s.radius, 2 * s.radius, [0, 1, 0]]
        : (() => { const k = s.size.indexOf(Math.max(...s.size)); const o = s.size.filter((_, j) => j !== k); return [(o[0] + o[1]) / 4, s.size[k], [0, 1, 2].map((j) => (j === k ? 1 : 0))]; })();
      const a = rotate(mid, i * 13 + 3, axis as [number, number, number]);
      const cos = Math.abs(a[0] * down[0] + a[1] * down[1] + a[2] * down[2]), sin = Math.sqrt(Math.max(0, 1 - cos * cos));
      cda += b.drag.normal * 2 * (r as number) * (len as number) * sin ** 3 + b.drag.axial * Math.PI * (r as number) ** 2 * cos ** 3;
    });
    // The point-mass run: dv/dt = g sin - mu g cos - rho C_dA v^2 / 2m, from rest, 40 m down.
    const mu = 0.04, rho = 1.2;
    let v = 0, s = 0;
    const dt = 1e-4;
    while (s < 40) {
      v += (G * Math.sin(SLOPE) - mu * G * Math.cos(SLOPE) - (rho * cda * v * v) / (2 * mass)) * dt;
      s += v * dt;
    }
    const start = momentumOf(c, frames[0].bodies.flat()).com;
    const at = frames.find((f) => {
      const com = momentumOf(c, f.bodies.flat()).com;
      return (com[2] - start[2]) * Math.cos(SLOPE) - (com[1] - start[1]) * Math.sin(SLOPE) >= 40;
    })!;
    const m = momentumOf(c, at.bodies.flat());
    const speed = m.vcom[1] * down[1] + m.vcom[2] * down[2];
    expect(speed / v).toBeGreaterThan(0.98);
    expect(speed / v).toBeLessThan(1.02);
    expect(speed).toBeGreaterThan(15); // a real in-run: triples take off near 70 km/h
    // Standing all the way: the torso's long axis within 35 degrees of the slope's normal, on the skis.
    for (const f of frames.filter((f) => f.t <= at.t)) {
      const up = rotate(f.bodies.flat(), c.bodyIndex('torso') * 13 + 3, [0, 1, 0]);
      expect(up[1] * Math.cos(SLOPE) + up[2] * Math.sin(SLOPE)).toBeGreaterThan(Math.cos(35 * Math.PI / 180));
    }
    expect(at.touching.sort()).toEqual([c.bodyIndex('ski_l'), c.bodyIndex('ski_r')]);
  });

  it('takes a jump off the big kicker that keeps angular momentum in a vacuum, skis included', async () => {
    const vacuum: SceneBundle = { ...bundle, scene: { ...bundle.scene, air: undefined } };
    const core = await newCore(vacuum);
    const frames = runMotion(core, JUMP, { trajectory: true }).trajectory!;
    const flight = auditFlight(c, frames, null)!;
    expect(flight.seconds).toBeGreaterThan(2); // a 25 m jump: seconds in the air
    expect(flight.momentum).toBeGreaterThan(5); // it rotates
    expect(flight.momentumDrift).toBeLessThan(0.01);
    expect(Math.abs(flight.fall / G - 1)).toBeLessThan(0.01);
    // The skis' share of the whole body's inertia about its lateral axis through the centre of mass.
    const pose = frames[flight.window.from + 50].bodies.flat();
    const com = momentumOf(c, pose).com;
    const lateral = rotate(pose, c.bodyIndex('pelvis') * 13 + 3, [1, 0, 0]);
    const about = (i: number) => {
      const b = c.bodies[i];
      const axisBody = [0, 1, 2].map((k) => rotate(pose, i * 13 + 3, [k === 0 ? 1 : 0, k === 1 ? 1 : 0, k === 2 ? 1 : 0]));
      const own = axisBody.reduce((sum, a, k) => sum + b.inertia[k] * (a[0] * lateral[0] + a[1] * lateral[1] + a[2] * lateral[2]) ** 2, 0);
      const r = [0, 1, 2].map((k) => pose[i * 13 + k] - com[k]);
      const along = r[0] * lateral[0] + r[1] * lateral[1] + r[2] * lateral[2];
      return own + b.mass * (r[0] ** 2 + r[1] ** 2 + r[2] ** 2 - along * along);
    };
    const total = c.bodies.reduce((sum, _, i) => sum + about(i), 0);
    const skis = about(c.bodyIndex('ski_l')) + about(c.bodyIndex('ski_r'));
    expect(skis / total).toBeGreaterThan(0.15); // the research notes' +30 % of a layout
  });

  it('slows the same jump in air: drag takes energy and angular momentum', async () => {
    const frames = runMotion(await newCore(bundle), JUMP, { trajectory: true }).trajectory!;
    const flight = auditFlight(c, frames, null)!;
    expect(flight.fall).toBeLessThan(G * 0.99);
    expect(flight.horizontalDrift).toBeGreaterThan(0.2);
  });

  it('is judged the same from the page\'s take as from the CLI\'s run', async () => {
    const core = await newCore(bundle);
    const cli = judgeRun(bundle, runMotion(core, JUMP, { trajectory: true }))!;
    const take = new Take(core, durationSteps(core, JUMP));
    take.simulate(JUMP.events);
    expect(cli.summary).toMatch(/in the air/);
    expect(judgeTake(take)).toEqual(cli);
  });
});

describe('the aerials presets', async () => {
  const bundle = await loadSceneBundle(nodeReader, 'aerials-site');
  const c = bundle.character;
  const core = await newCore(bundle);
  const index = await loadIndex(nodeReader);
  const presets = index.motions.filter((m) => m.scene === 'aerials-site');

  it('are in the index, each under its code', () => {
    expect(presets.length).toBeGreaterThan(0);
    for (const p of presets) expect(p.file).toBe(`motions/aerial-${p.code}.json`);
  });

  for (const preset of presets) {
    it(`${preset.code}: is judged as its code, lands on the skis and rides away standing`, () => {
      const motion = loadMotion(preset.file);
      const result = runMotion(core, motion, { trajectory: true });
      const verdict = judgeRun(bundle, result) as AerialsVerdict;
      expect(result.blownUp).toBe(false);
      expect(verdict.code).toBe(preset.code);
      expect(verdict.landing).toBe('landed');
      const last = result.trajectory!.at(-1)!;
      const up = rotate(last.bodies.flat(), c.bodyIndex('torso') * 13 + 3, [0, 1, 0]);
      expect(up[1]).toBeGreaterThan(Math.cos(30 * Math.PI / 180));
      expect(last.touching.sort()).toEqual([c.bodyIndex('ski_l'), c.bodyIndex('ski_r')]);
      const take = new Take(core, durationSteps(core, motion));
      take.simulate(motion.events);
      expect(judgeTake(take)).toEqual(verdict);
    });
  }

  it('bL: the timing optimizer moves the landing press to a landing no worse, whose cost a full run confirms', async () => {
    const motion = loadMotion('motions/aerial-bL.json');
    const landing = motion.events.findIndex((e) => e.action === 'landing');
    const { result } = await optimizeMotion(core, motion, landing, 0.3, 11);
    expect(result.best).toBeDefined();
    expect(result.previous.cost).not.toBeNull();
    expect(result.best!.cost!).toBeLessThanOrEqual(result.previous.cost!);
    // The cost is the body axis against the hill's normal at touchdown (+1 for another contact).
    const check = { ...motion, events: motion.events.map((e, i) => (i === landing ? { ...e, t: result.best!.t } : e)) };
    runMotion(core, check);
    const t = core.touchdown()!;
    expect(t.windowClosed).toBe(true);
    expect((t.axisErrorDeg * Math.PI) / 180 + (t.otherContact ? 1 : 0)).toBe(result.best!.cost);
  });
});
