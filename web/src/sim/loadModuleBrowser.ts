// Loads the simulation module in a browser (inside the worker): Vite serves the .wasm as an asset.
import factory from './generated/airtime_sim.mjs';
import wasmUrl from './generated/airtime_sim.wasm?url';
import type { AirtimeModule, ModuleFactory } from './abi';

export function loadModuleBrowser(onAbort: (what: unknown) => void): Promise<AirtimeModule> {
  return (factory as unknown as ModuleFactory)({ locateFile: () => wasmUrl, onAbort, print: () => {}, printErr: (t) => console.warn(t) });
}
