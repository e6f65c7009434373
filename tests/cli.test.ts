// The airtime command as a user runs it: real files in, JSON out, one-line errors.
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { describe, expect, it } from 'vitest';
import { MODELS_DIR } from '../web/src/model/nodeReader';

const run = promisify(execFile);
const BIN = new URL('../bin/airtime.mjs', import.meta.url).pathname;
const PRESET = MODELS_DIR + 'motions/dive-101b.json';

async function airtime(...args: string[]) {
  try {
    const { stdout, stderr } = await run('node', [BIN, ...args]);
    return { code: 0, stdout, stderr };
  } catch (e) {
    const err = e as { code: number; stdout: string; stderr: string };
    return { code: err.code, stdout: err.stdout, stderr: err.stderr };
  }
}

describe('airtime sim', () => {
  it('prints one JSON object with the run\'s figures', async () => {
    const { code, stdout } = await airtime('sim', PRESET);
    expect(code).toBe(0);
    expect(stdout.trim().split('\n')).toHaveLength(1);
    const out = JSON.parse(stdout);
    expect(out.simTime).toBeGreaterThan(2);
    expect(out.steps).toBeGreaterThan(1000);
    expect(out.wallTime).toBeGreaterThan(0);
    expect(out.realtimeFactor).toBeCloseTo(out.simTime / out.wallTime, 0);
    expect(out.stateHash).toMatch(/^[0-9a-f]{16}$/);
    expect(out.entryCost).toBeGreaterThan(0);
  });

  it('writes the trajectory export in the documented form', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'airtime-'));
    const file = join(dir, 'trajectory.json');
    const { code, stdout } = await airtime('sim', PRESET, '--trajectory', file);
    expect(code).toBe(0);
    const summary = JSON.parse(stdout);
    const t = JSON.parse(readFileSync(file, 'utf8'));
    expect(t.format).toBe('airtime-trajectory');
    expect(t.version).toBe(1);
    expect(t.dt).toBe(0.01);
    expect(t.gravity).toEqual([0, -9.81, 0]);
    expect(t.waterSurfaceY).toBe(0);
    expect(t.bodies.map((b: { name: string }) => b.name)).toEqual([
      'pelvis', 'torso', 'head', 'upper_arm_l', 'upper_arm_r', 'forearm_l', 'forearm_r',
      'thigh_l', 'thigh_r', 'shank_l', 'shank_r', 'foot_l', 'foot_r',
    ]);
    for (const b of t.bodies) expect(b.inertia).toHaveLength(6);
    expect(t.frames[0].t).toBe(0);
    expect(t.frames[1].t).toBeCloseTo(0.01, 9);
    // Frames stay on the 10 ms grid up to the end of the run.
    expect(t.frames.at(-1).t).toBeLessThanOrEqual(summary.simTime);
    expect(t.frames.at(-1).t).toBeGreaterThan(summary.simTime - 0.01);
    // Standing at t = 0: both feet on the platform; each body row is p(3) q(4) v(3) w(3).
    expect(t.frames[1].touching.sort()).toEqual([11, 12]);
    for (const row of t.frames[0].bodies) {
      expect(row).toHaveLength(13);
      expect(Math.hypot(row[3], row[4], row[5], row[6])).toBeCloseTo(1, 9);
    }
    // The last frame is under water.
    expect(t.frames.at(-1).bodies[2][1]).toBeLessThan(0);
  });

  it('rejects a broken motion file with one line that names the problem', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'airtime-'));
    const bad = join(dir, 'bad.json');
    const doc = JSON.parse(readFileSync(PRESET, 'utf8'));
    doc.events[1].y = 'high';
    writeFileSync(bad, JSON.stringify(doc));
    const r = await airtime('sim', bad);
    expect(r.code).toBe(1);
    expect(r.stdout).toBe('');
    expect(r.stderr).toBe(`airtime: ${bad}: events[1].y: expected a finite number, got the string "high"\n`);

    writeFileSync(bad, '{"format": "airtime-motion", "version": 1, "scene": "platform-5m", "events": [');
    const truncated = await airtime('sim', bad);
    expect(truncated.code).toBe(1);
    expect(truncated.stderr).toMatch(/^airtime: .*bad\.json: not valid JSON/);
    expect(truncated.stderr.trim().split('\n')).toHaveLength(1);

    const missing = await airtime('sim', join(dir, 'nope.json'));
    expect(missing.code).toBe(1);
    expect(missing.stderr).toMatch(/nope\.json: cannot read the file/);
  });

  it('names an unknown scene and an unknown command', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'airtime-'));
    const f = join(dir, 'm.json');
    writeFileSync(f, JSON.stringify({ format: 'airtime-motion', version: 1, scene: 'moon-base', events: [] }));
    const r = await airtime('sim', f);
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(/^airtime: index\.json: scenes: no scene "moon-base"/);
    const u = await airtime('fly');
    expect(u.code).toBe(2);
    expect(u.stderr).toMatch(/unknown command "fly"/);
  });

  it('names an unknown option and an option without its value, with the usage', async () => {
    const a = await airtime('sim', PRESET, '--trajectroy', 'out.json');
    expect(a.code).toBe(2);
    expect(a.stderr).toMatch(/^airtime: Unknown option '--trajectroy'/);
    expect(a.stderr).toMatch(/usage:/);
    const b = await airtime('optimize', PRESET, '--event');
    expect(b.code).toBe(2);
    expect(b.stderr).toMatch(/^airtime: Option '--event <value>' argument missing/);
  });
});

describe('airtime link and optimize', () => {
  it('prints a link that sim accepts in place of the file, with the same final state', async () => {
    const link = await airtime('link', PRESET, '--base', 'https://airtime.example/app/');
    expect(link.code).toBe(0);
    expect(link.stdout).toMatch(/^https:\/\/airtime\.example\/app\/#motion=[A-Za-z0-9_-]+\n$/);
    const fromLink = JSON.parse((await airtime('sim', link.stdout.trim())).stdout);
    const fromFile = JSON.parse((await airtime('sim', PRESET)).stdout);
    expect(fromLink.stateHash).toBe(fromFile.stateHash);
    const broken = await airtime('sim', link.stdout.trim().slice(0, -15));
    expect(broken.code).toBe(1);
    expect(broken.stderr).toMatch(/^airtime: share link: the motion data is/);
  });

  it('optimizes an event\'s time, prints every sample and writes the improved motion', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'airtime-'));
    const worse = join(dir, 'worse.json');
    const doc = JSON.parse(readFileSync(PRESET, 'utf8'));
    doc.events[4].t = Number((doc.events[4].t - 0.12).toFixed(3));
    writeFileSync(worse, JSON.stringify(doc));
    const out = join(dir, 'better.json');
    const r = await airtime('optimize', worse, '--event', '4', '--range', '0.2', '--samples', '9', '--out', out);
    expect(r.code).toBe(0);
    const res = JSON.parse(r.stdout);
    expect(res.samples).toHaveLength(9);
    expect(res.best.cost).toBeLessThan(res.previous.cost);
    const costs = res.samples.filter((s: { cost: number | null }) => s.cost !== null).map((s: { cost: number }) => s.cost);
    expect(res.best.cost).toBe(Math.min(...costs));
    const better = JSON.parse(readFileSync(out, 'utf8'));
    expect(better.events[4].t).toBe(res.best.t);
    const sim = JSON.parse((await airtime('sim', out)).stdout);
    expect(sim.entryCost).toBeCloseTo(res.best.cost, 6);
    const bad = await airtime('optimize', worse, '--event', '7');
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(/there is no event 7/);
  });

  it('find: asked for a dive no preset holds (105C), it writes a motion that the judge, through sim, calls 105C', async () => {
    const index = JSON.parse(readFileSync(MODELS_DIR + 'index.json', 'utf8')) as { motions: { code?: string }[] };
    expect(index.motions.map((m) => m.code)).not.toContain('105C');
    const dir = mkdtempSync(join(tmpdir(), 'airtime-'));
    const out = join(dir, 'found.json');
    const r = await airtime('find', 'platform-5m', '105C', '--budget', '90', '--out', out);
    expect(r.code).toBe(0);
    const res = JSON.parse(r.stdout);
    expect(res.found).toBe(true);
    expect(res.judge.code).toBe('105C');
    // The answer stands on its own: simulated again from the file, the judge says the same.
    const sim = JSON.parse((await airtime('sim', out)).stdout);
    expect(sim.judge.code).toBe('105C');
    expect(sim.judge.entry.headFirst).toBe(true);
    expect(sim.judge.entry.angleDeg).toBeLessThanOrEqual(12);
    const unknown = await airtime('find', 'platform-5m', 'XYZ');
    expect(unknown.code).toBe(2);
    expect(unknown.stderr).toMatch(/XYZ is not a stunt the diving judge can name/);
  }, 120_000);

  it('find: asked for a half-pipe hit no pipe preset holds (a bs0 straight air, no grab), it writes a run the judge, through sim, calls a bs0 ridden away', async () => {
    const index = JSON.parse(readFileSync(MODELS_DIR + 'index.json', 'utf8')) as { motions: { code?: string; scene: string }[] };
    expect(index.motions.filter((m) => m.scene.startsWith('halfpipe')).map((m) => m.code)).not.toContain('bs0');
    const out = join(mkdtempSync(join(tmpdir(), 'airtime-')), 'found.json');
    const r = await airtime('find', 'halfpipe-18ft', 'bs0', '--budget', '90', '--out', out);
    expect(r.code).toBe(0);
    expect(JSON.parse(r.stdout)).toMatchObject({ found: true, judge: { code: 'bs0', landing: 'riding away' } });
    const found = JSON.parse(readFileSync(out, 'utf8')) as { events: { action: string }[] };
    expect(found.events.map((e) => e.action)).not.toContain('grab-front');
    expect(found.events.map((e) => e.action)).not.toContain('grab-back');
    const sim = JSON.parse((await airtime('sim', out)).stdout);
    expect(sim.judge).toMatchObject({ code: 'bs0', grab: null, landing: 'riding away' });
  }, 120_000);

  it('check: a challenge link is judged by simulating its motion; a forged goal is refused', async () => {
    const link = (await airtime('link', MODELS_DIR + 'motions/dive-205c.json', '--goal', '{"stunt":"205C","within":5}')).stdout.trim();
    const met = await airtime('check', link);
    expect(met.code).toBe(0);
    expect(JSON.parse(met.stdout)).toMatchObject({ says: 'enter a 205C within 5° of vertical', met: true, judge: { code: '205C' } });
    // The same goal with another dive's motion: the link cannot say it is met.
    const other = (await airtime('link', PRESET, '--goal', '{"stunt":"205C","within":5}')).stdout.trim();
    const notMet = await airtime('check', other);
    expect(notMet.code).toBe(5);
    expect(JSON.parse(notMet.stdout)).toMatchObject({ met: false, why: 'the judge calls this take 101B, not 205C' });
    const forged = await airtime('check', link.replace(/goal=.*/, 'goal=' + encodeURIComponent('{"stunt":"205C","met":true}')));
    expect(forged.code).not.toBe(0);
    expect(forged.stderr).toMatch(/goal\.met: is not a goal field/);
  }, 60_000);
});

describe('airtime converge', () => {
  const rows = (stdout: string) =>
    stdout.split('\n').filter((l) => /^\| \d+ \|/.test(l)).map((l) => {
      const c = l.split('|').slice(1, -1).map((s) => s.trim());
      return { iterations: Number(c[0]), judged: c[2], touching: Number(c[3]), free: Number(c[4]), takeoff: parseFloat(c[6]), hash: c[8] };
    });

  it('replays the motion at each count: the authored count is the motion as sim runs it, and fewer sweeps open the joints and weaken the push', async () => {
    const sim = JSON.parse((await airtime('sim', PRESET)).stdout);
    const { code, stdout } = await airtime('converge', PRESET, '--iterations', '20,8');
    expect(code).toBe(0);
    const [at20, at8] = rows(stdout);
    expect(at20).toMatchObject({ iterations: 20, judged: '101B', hash: sim.stateHash });
    expect(at8.iterations).toBe(8);
    expect(at8.hash).not.toBe(sim.stateHash);
    expect(at8.touching).toBeGreaterThan(at20.touching);
    expect(at8.takeoff).toBeLessThan(at20.takeoff);
  });

  it('names a bad iteration list', async () => {
    const { code, stderr } = await airtime('converge', PRESET, '--iterations', '20,-1');
    expect(code).toBe(2);
    expect(stderr).toContain('--iterations takes whole numbers from 0 (ODE\'s direct solver) to 500, got "20,-1"');
  });
});
