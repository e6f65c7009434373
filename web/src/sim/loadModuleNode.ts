// Loads the simulation module in Node. Emscripten 3.1.6's web/worker glue cannot fetch a file path,
// so the .wasm bytes are read here and handed over as wasmBinary.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { AirtimeModule, ModuleFactory } from './abi';

const generated = new URL('./generated/', import.meta.url);

export async function loadModuleNode(): Promise<AirtimeModule> {
  const wasmPath = fileURLToPath(new URL('airtime_sim.wasm', generated));
  let wasmBinary: Uint8Array;
  try {
    wasmBinary = readFileSync(wasmPath);
  } catch {
    throw new Error(`simulation module not built (${wasmPath} missing): run npm run build:wasm`);
  }
  const { default: factory } = (await import(new URL('airtime_sim.mjs', generated).href)) as { default: ModuleFactory };
  return factory({ wasmBinary, print: () => {}, printErr: (t) => process.stderr.write(t + '\n') });
}
