// Module worker entry: the simulation runs here, off the page's main thread.
//   new Worker(new URL('./sim.worker.ts', import.meta.url), { type: 'module' })
import { fetchReader } from '../model/readers';
import { loadModuleBrowser } from '../sim/loadModuleBrowser';
import type { Endpoint } from './protocol';
import { attachSimWorker } from './simWorker';

attachSimWorker(self as unknown as Endpoint, {
  loadModule: loadModuleBrowser,
  reader: fetchReader,
});
