// Entry point of the page: starts the app (it finds the elements of index.html), exposes test info.
import './styles.css';
import { App } from './app/App';
import type { TestInfo } from './app/TestInfo';

declare global {
  interface Window {
    /** Read-only information for automated tests (time, events, hashes, frames rendered, ...). */
    readonly __airtime?: TestInfo;
  }
}

const app = new App();
Object.defineProperty(window, '__airtime', { value: app.testInfo(), writable: false, configurable: false });
void app.start();
