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
    expect(define('SIM_ABI_VERSION')).toBe(SIM_ABI_VERSION);
    expect(define('SIM_FRAME_FLOATS_PER_BODY')).toBe(FRAME_FLOATS_PER_BODY);
    expect(define('SIM_STATE_DOUBLES_PER_BODY')).toBe(STATE_DOUBLES_PER_BODY);
    expect(define('SIM_METRIC_COUNT')).toBe(METRIC.count);
    expect(define('SIM_METRIC_ENTRY_COST')).toBe(METRIC.entryCost);
    expect(define('SIM_STABILIZER_LEAN')).toBe(STABILIZER.lean);
    expect(define('SIM_STABILIZER_LEAN_ANGLE')).toBe(STABILIZER.leanAngle);
    expect(define('SIM_STABILIZER_ACTIVE')).toBe(STABILIZER.active);
    expect(define('SIM_STABILIZER_COUNT')).toBe(STABILIZER.count);
    expect(define('SIM_PROBE_MAX_CONTACTS')).toBe(PROBE.maxContacts);
    expect(define('SIM_PROBE_HEADER')).toBe(PROBE.header);
    expect(define('SIM_PROBE_CONTACT_DOUBLES')).toBe(PROBE.contactDoubles);
    expect(define('SIM_PROBE_TARGET')).toBe(PROBE.target);
    expect(define('SIM_PROBE_SUPPORT')).toBe(PROBE.support);
    expect(define('SIM_PROBE_COM')).toBe(PROBE.com);
    expect(PROBE_COUNT).toBe(PROBE.header + PROBE.maxContacts * PROBE.contactDoubles);
    expect(define('SIM_PROFILE_PHASES')).toBe(PROFILE.phases.length);
    expect(define('SIM_PROFILE_PARTS')).toBe(PROFILE.parts);
    expect(define('SIM_PROFILE_ROWS')).toBe(PROFILE.rows);
    expect(define('SIM_PROFILE_ITERATIONS')).toBe(PROFILE.iterations);
    expect(define('SIM_PROFILE_AFTER')).toBe(PROFILE.after);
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
