// Module worker entry for one member of the timing-optimization pool.
import { fetchReader } from '../model/readers';
import { loadModuleBrowser } from '../sim/loadModuleBrowser';
import { attachOptimizeWorker } from './optimizeWorker';
import type { Endpoint } from './protocol';

attachOptimizeWorker(self as unknown as Endpoint, {
  loadModule: loadModuleBrowser,
  reader: fetchReader,
});
