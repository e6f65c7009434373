// The hand-written TypeScript view of the module (abi.ts) against the built .wasm.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { METRIC, PROBE, PROBE_COUNT, PROFILE, SIM_ABI_VERSION, STABILIZER, STATE_DOUBLES_PER_BODY, FRAME_FLOATS_PER_BODY } from '../web/src/sim/abi';
import { loadModuleNode } from '../web/src/sim/loadModuleNode';

const header = readFileSync(new URL('../wasm/include/airtime_sim.h', import.meta.url), 'utf8');
const define = (name: string) => Number(new RegExp(`#define ${name} (\\d+)`).exec(header)![1]);

describe('ABI', () => {
  it('matches the header: version, layouts and every exported function', async () => {
    const m = await loadModuleNode();
    expect(m._sim_abi_version()).toBe(SIM_ABI_VERSION);
    // Every layout constant TypeScript mirrors, against the header's #define.
    const mirrored: [string, number][] = [
      ['SIM_ABI_VERSION', SIM_ABI_VERSION], ['SIM_FRAME_FLOATS_PER_BODY', FRAME_FLOATS_PER_BODY], ['SIM_STATE_DOUBLES_PER_BODY', STATE_DOUBLES_PER_BODY],
      ['SIM_METRIC_COUNT', METRIC.count], ['SIM_METRIC_ENTRY_COST', METRIC.entryCost],
      ['SIM_STABILIZER_LEAN', STABILIZER.lean], ['SIM_STABILIZER_LEAN_ANGLE', STABILIZER.leanAngle], ['SIM_STABILIZER_ACTIVE', STABILIZER.active], ['SIM_STABILIZER_COUNT', STABILIZER.count],
      ['SIM_PROBE_MAX_CONTACTS', PROBE.maxContacts], ['SIM_PROBE_HEADER', PROBE.header], ['SIM_PROBE_CONTACT_DOUBLES', PROBE.contactDoubles],
      ['SIM_PROBE_TARGET', PROBE.target], ['SIM_PROBE_SUPPORT', PROBE.support], ['SIM_PROBE_COM', PROBE.com],
      ['SIM_PROFILE_PHASES', PROFILE.phases.length], ['SIM_PROFILE_PARTS', PROFILE.parts], ['SIM_PROFILE_ROWS', PROFILE.rows], ['SIM_PROFILE_ITERATIONS', PROFILE.iterations], ['SIM_PROFILE_AFTER', PROFILE.after],
    ];
    for (const [name, value] of mirrored) expect(define(name), name).toBe(value);
    expect(PROBE_COUNT).toBe(PROBE.header + PROBE.maxContacts * PROBE.contactDoubles);
    const declared = [...header.matchAll(/^\S[^()\n]*?\b(sim_\w+)\(/gm)].map((x) => x[1]);
    expect(declared.length).toBeGreaterThan(30);
    for (const name of declared) expect(typeof (m as unknown as Record<string, unknown>)['_' + name], name).toBe('function');
  });

  it('refuses to step before a scene is built', async () => {
    const m = await loadModuleNode();
    expect(m._sim_step(10)).toBe(2);
    expect(m._sim_finalize()).toBe(-1);
    expect(m.UTF8ToString(m._sim_last_error())).toBe('sim_begin was not called');
  });
});
