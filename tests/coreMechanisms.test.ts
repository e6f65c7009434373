// Two core mechanisms through the raw C ABI (the layouts of wasm/include/airtime_sim.h), before
// any scene format carries them: triangle-mesh terrain, and the continuous control channels the
// gamepad will drive.
import { describe, expect, it } from 'vitest';
import { CHANNEL_DRIVE, JOINT, SHAPE, SIM_MAX_CHANNELS, STATE_DOUBLES_PER_BODY, type AirtimeModule } from '../web/src/sim/abi';
import { loadModuleNode } from '../web/src/sim/loadModuleNode';
import { bench, sphere } from './benches';
import { newCore } from './helpers';

const DT = 0.002;
const DEG_RAD = Math.PI / 180;
const R = 0.05;

function raw(m: AirtimeModule) {
  const io = new Float64Array(m.HEAPF64.buffer, m._sim_io_ptr(), 512);
  const put = (values: number[]) => {
    io.fill(0);
    io.set(values);
  };
  const ok = (result: number, what: string) => {
    if (result < 0) throw new Error(`${what}: ${m.UTF8ToString(m._sim_last_error())}`);
    return result;
  };
  const begin = (gravity: number) => {
    put([DT, gravity, 0.2, 1e-5, 60, 20, 0.6]);
    ok(m._sim_begin(), 'begin');
  };
  const sphere = (pos: number[], collides: boolean) => {
    put([SHAPE.sphere, R, 0, 0, 1, 0.001, 0.001, 0.001, ...pos, collides ? 1 : 0, 0, 0, -1, 0, 0, 0, 1]);
    return ok(m._sim_add_body(), 'body');
  };
  const state = (body: number) => {
    m._sim_write_state();
    return Array.from(new Float64Array(m.HEAPF64.buffer, m._sim_state_ptr() + body * STATE_DOUBLES_PER_BODY * 8, STATE_DOUBLES_PER_BODY));
  };
  const finalize = () => {
    ok(m._sim_finalize(), 'finalize');
    put([0, 0, 0, 0, 0]);
    ok(m._sim_reset(), 'reset');
  };
  return { io, put, ok, begin, sphere, state, finalize };
}

describe('a triangle-mesh static', () => {
  /** A square 4 m a side at height h, two triangles, counter-clockwise seen from above, plus a
   *  ramp rising along +x beside it. */
  function meshScene(m: AirtimeModule, h: number, slopeDeg: number, ballAt: number[]) {
    const s = raw(m);
    s.begin(-9.81);
    s.sphere(ballAt, true);
    const rise = 4 * Math.tan((slopeDeg * Math.PI) / 180);
    const vertices = [
      -2, h, -2, 2, h, -2, 2, h, 2, -2, h, 2, // the flat square, x -2..2
      2, h, -2, 6, h + rise, -2, 6, h + rise, 2, 2, h, 2, // the ramp, x 2..6
    ];
    const triangles = [0, 2, 1, 0, 3, 2, 4, 6, 5, 4, 7, 6];
    new Float64Array(m.HEAPF64.buffer, m._sim_build_ptr(), vertices.length + triangles.length).set([...vertices, ...triangles]);
    s.put([SHAPE.mesh, vertices.length / 3, triangles.length / 3, 0, 0, 0, 0, 0, 0.8, -1]);
    s.ok(m._sim_add_static(), 'mesh');
    s.finalize();
    return s;
  }

  it('holds a ball dropped on it at its surface', async () => {
    const m = await loadModuleNode();
    const s = meshScene(m, 0.3, 20, [0.5, 1, 0.5]);
    m._sim_step(Math.round(1.5 / DT));
    const p = s.state(0);
    expect(p[1] - R).toBeCloseTo(0.3, 2);
    expect(Math.hypot(p[7], p[8], p[9])).toBeLessThan(0.01);
  });

  it('rolls a ball down its ramp, off the slope its triangles make', async () => {
    const m = await loadModuleNode();
    const slope = 20;
    const s = meshScene(m, 0, slope, [5, 2, 0]);
    // Resting on the ramp (contact), then rolling down the slope toward -x.
    m._sim_step(Math.round(0.8 / DT));
    const a = s.state(0);
    m._sim_step(Math.round(0.3 / DT));
    const b = s.state(0);
    expect(b[0]).toBeLessThan(a[0]);
    const heightOnRamp = (x: number) => Math.max(0, (x - 2) * Math.tan((slope * Math.PI) / 180));
    const normalLift = R / Math.cos((slope * Math.PI) / 180);
    expect(b[1]).toBeCloseTo(heightOnRamp(b[0]) + normalLift, 2);
  });

  it('refuses a triangle whose vertex index is out of range, naming the triangle', async () => {
    const m = await loadModuleNode();
    const s = raw(m);
    s.begin(-9.81);
    s.sphere([0, 1, 0], true);
    new Float64Array(m.HEAPF64.buffer, m._sim_build_ptr(), 15).set([0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, 1, 0, 1, 3]);
    s.put([SHAPE.mesh, 3, 2, 0, 0, 0, 0, 0, 1, -1]);
    expect(m._sim_add_static()).toBe(-1);
    expect(m.UTF8ToString(m._sim_last_error())).toBe('mesh triangle 1 has a vertex index out of range');
  });
});

describe('continuous control channels', () => {
  /** A bar hinged to a fixed-in-space anchor body by one servo dof, and a channel driving it. */
  async function rig() {
    const m = await loadModuleNode();
    const s = raw(m);
    s.begin(0);
    s.sphere([0, 0, 0], false);
    s.put([SHAPE.capsule, 0.03, 0.5, 0, 1, 0.02, 0.001, 0.02, 0, -0.3, 0, 0, 0, 0, -1, 0, 0, 0, 1]);
    s.ok(m._sim_add_body(), 'bar');
    s.put([JOINT.hinge, 0, 1, 0, 0, 0, 1, 0, 0, 1, -2, 2, 40, 2, 500]);
    s.ok(m._sim_add_joint(), 'hinge');
    s.put([0, CHANNEL_DRIVE.dof, 0, 0.8, 0.4]); // channel 0: +0.8 rad at +1, -0.4 rad at -1
    s.ok(m._sim_add_channel_drive(), 'drive');
    s.finalize();
    const angle = () => {
      m._sim_write_dof_angles();
      return new Float64Array(m.HEAPF64.buffer, m._sim_dof_angle_ptr(), 1)[0];
    };
    const target = () => new Float64Array(m.HEAPF64.buffer, m._sim_dof_target_ptr(), 1)[0];
    const set = (...values: number[]) => {
      s.put([...values, ...Array(SIM_MAX_CHANNELS - values.length).fill(NaN)]);
      return m._sim_set_channels();
    };
    return { m, s, angle, target, set };
  }

  it('moves a dof\'s target by the gain for the value\'s sign, and the servo follows', async () => {
    const { m, angle, target, set } = await rig();
    expect(set(0.5)).toBe(0);
    m._sim_step(Math.round(1 / DT));
    m._sim_write_dof_angles();
    expect(target()).toBeCloseTo(0.4, 12);
    expect(angle()).toBeCloseTo(0.4, 2);
    set(-1);
    m._sim_step(Math.round(1 / DT));
    m._sim_write_dof_angles();
    expect(target()).toBeCloseTo(-0.4, 12);
    expect(angle()).toBeCloseTo(-0.4, 2);
  });

  it('keeps the channel values in snapshots, so a restored run continues bit for bit', async () => {
    const { m, set } = await rig();
    set(0.7);
    m._sim_step(100);
    m._sim_snapshot_save();
    const saved = new Uint8Array(m.HEAPU8.buffer, m._sim_snapshot_ptr(), m._sim_snapshot_size()).slice();
    m._sim_step(200);
    const straight = m.UTF8ToString(m._sim_state_hash());
    set(-0.9); // a different input after the snapshot
    new Uint8Array(m.HEAPU8.buffer, m._sim_snapshot_ptr(), saved.length).set(saved);
    m._sim_snapshot_load();
    expect(new Float64Array(m.HEAPF64.buffer, m._sim_channel_ptr(), 1)[0]).toBe(0.7);
    m._sim_step(200);
    expect(m.UTF8ToString(m._sim_state_hash())).toBe(straight);
  });

  it('refuses a value that is not finite, and a drive on a dof that does not exist', async () => {
    const { m, set } = await rig();
    expect(set(Infinity)).toBe(-1);
    expect(m.UTF8ToString(m._sim_last_error())).toBe('channel 0 is not a finite number');
    const s = raw(m);
    s.begin(0);
    s.sphere([0, 0, 0], false);
    s.put([0, CHANNEL_DRIVE.dof, 3, 1, 1]);
    expect(m._sim_add_channel_drive()).toBe(-1);
    expect(m.UTF8ToString(m._sim_last_error())).toBe('channel drive dof out of range');
  });
});

describe('a palette\'s continuous channel', () => {
  // A link on a hinge on a heavy base, its dof driven by one channel: +30° at +1, -10° at -1.
  const rig = (extra?: object) => bench({
    bodies: [sphere('base', 1e4, 1e3, [0, 0, 0]), sphere('link', 1, 0.1, [0, 0, 0])],
    joints: [{ name: 'hinge', type: 'hinge', parent: 'base', child: 'link', anchor: [0, 0, 0], torqueLimit: 1e6,
      dofs: [{ name: 'turn', axis: [1, 0, 0], range: [-90, 90], kp: 40, kd: 4 }] }],
    paletteExtra: { channels: [{ id: 'lean', label: 'lean', drives: [{ dof: 'hinge.turn', plus: 30, minus: -10 }] }], ...extra },
  });

  it('offsets its dof\'s target by the drive for each side of 0, and the servo follows', async () => {
    const core = await newCore(rig());
    const angle = () => {
      const out = new Float64Array(core.dofCount);
      core.readDofs(out);
      return out[0] / DEG_RAD;
    };
    core.setChannels([0.5]);
    core.step(Math.round(2 / core.dt));
    expect(angle()).toBeCloseTo(15, 1);
    core.setChannels([-1]);
    core.step(Math.round(2 / core.dt));
    expect(angle()).toBeCloseTo(-10, 1);
  });

  it('is refused with a message naming the field when it drives a dof the character lacks', () => {
    expect(() => rig({ channels: [{ id: 'lean', label: 'lean', drives: [{ dof: 'hinge.twist', plus: 30, minus: -10 }] }] }))
      .toThrow(/bench palette: channels\[0\]\.drives\[0\]\.dof: no dof "hinge\.twist"/);
  });
});
