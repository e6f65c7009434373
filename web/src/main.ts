// Entry point of the page: finds the elements of index.html, starts the app, exposes test info.
import './styles.css';
import { App, type AppElements, type TestInfo } from './app/App';

declare global {
  interface Window {
    /** Read-only information for automated tests (time, events, hash, frames rendered, ...). */
    readonly __airtime?: TestInfo;
  }
}

function byId<T extends HTMLElement>(id: string): T {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html has no #${id}`);
  return el as T;
}

const elements: AppElements = {
  viewport: byId('viewport'),
  viewMessage: byId('view-message'),
  palette: byId('palette'),
  timeline: byId('timeline'),
  eventDetail: byId('event-detail'),
  play: byId('btn-play'),
  reset: byId('btn-reset'),
  clear: byId('btn-clear'),
  speed: byId('speed'),
  motions: byId('motion-select'),
  exportTake: byId('btn-export'),
  importTake: byId('import-file'),
  simTime: byId('sim-time'),
  entryCost: byId('entry-cost'),
  entryDetail: byId('entry-detail'),
  stateHash: byId('state-hash'),
  message: byId('status-message'),
  sceneName: byId('scene-name'),
  takeName: byId('take-name'),
  errorBanner: byId('error-banner'),
  errorText: byId('error-text'),
  errorAction: byId('error-action'),
  errorDismiss: byId('error-dismiss'),
};

const app = new App(elements);
Object.defineProperty(window, '__airtime', { value: app.testInfo(), writable: false, configurable: false });
void app.start();
