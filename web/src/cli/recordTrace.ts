// Development aid: runs a motion on the wasm module and writes every ABI call with the io mailbox
// contents it read, so wasm/native/replay.cpp can replay the identical run natively (profiling).
//   npx tsx web/src/cli/recordTrace.ts <motion.json> <out.trace>
import { readFileSync, writeFileSync } from 'node:fs';
import { loadSceneBundle } from '../model/bundle';
import { parseMotion } from '../model/motion';
import { nodeReader } from '../model/nodeReader';
import type { AirtimeModule } from '../sim/abi';
import { loadModuleNode } from '../sim/loadModuleNode';
import { runMotion } from '../sim/runMotion';
import { SimCore } from '../sim/SimCore';

const [file, out] = process.argv.slice(2);
const motion = parseMotion(file, readFileSync(file, 'utf8'));
const bundle = await loadSceneBundle(nodeReader, motion.scene);
const real = await loadModuleNode();
const io = new Float64Array(real.HEAPF64.buffer, real._sim_io_ptr(), 512);
const lines: string[] = [];
const traced = new Set(['_sim_begin', '_sim_add_body', '_sim_add_joint', '_sim_add_static', '_sim_set_water',
  '_sim_set_balance_config', '_sim_finalize', '_sim_reset', '_sim_set_targets', '_sim_set_balance', '_sim_set_gain_scale']);
const module = new Proxy(real, {
  get(target, key: string) {
    const value = (target as unknown as Record<string, unknown>)[key];
    if (typeof value !== 'function') return value;
    if (key === '_sim_step') return (n: number) => { lines.push(`step ${n}`); return real._sim_step(n); };
    if (!traced.has(key)) return value;
    return () => {
      let used = 511;
      while (used > 0 && io[used] === 0) used--;
      lines.push(`${key.slice(5)} ${used + 1} ${Array.from(io.subarray(0, used + 1), (v) => (Number.isNaN(v) ? 'nan' : v.toPrecision(17))).join(' ')}`);
      return (value as () => number)();
    };
  },
}) as AirtimeModule;
const result = runMotion(new SimCore(module, bundle), motion);
writeFileSync(out, lines.join('\n') + '\n');
console.log(`${lines.length} calls, wasm hash ${result.stateHash}`);
