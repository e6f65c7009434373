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
// Every call that reads the io mailbox (and, for a height field or mesh, the build buffer).
const traced = /^_sim_(begin|add_\w+|set_\w+|finalize|reset)$/;
const numbers = (a: ArrayLike<number>) => Array.from(a, (v) => (Number.isNaN(v) ? 'nan' : v.toPrecision(17))).join(' ');
const module = new Proxy(real, {
  get(target, key: string) {
    const value = (target as unknown as Record<string, unknown>)[key];
    if (typeof value !== 'function') return value;
    if (key === '_sim_step') return (n: number) => { lines.push(`step ${n}`); return real._sim_step(n); };
    if (key === '_sim_enable_stabilizer') return (on: number) => { lines.push(`enable_stabilizer ${on}`); return real._sim_enable_stabilizer(on); };
    if (!traced.test(key)) return value;
    return () => {
      if (key === '_sim_add_static' && (io[0] === 4 || io[0] === 5)) {
        const n = io[0] === 4 ? io[3] * io[4] : 3 * (io[1] + io[2]);
        // The build buffer exists from sim_begin on: read it at the call.
        lines.push(`build ${n} ${numbers(new Float64Array(real.HEAPF64.buffer, real._sim_build_ptr(), n))}`);
      }
      let used = 511;
      while (used > 0 && io[used] === 0) used--;
      lines.push(`${key.slice(5)} ${used + 1} ${numbers(io.subarray(0, used + 1))}`);
      return (value as () => number)();
    };
  },
}) as AirtimeModule;
const result = runMotion(new SimCore(module, bundle), motion);
writeFileSync(out, lines.join('\n') + '\n');
console.log(`${lines.length} calls, wasm hash ${result.stateHash}`);
