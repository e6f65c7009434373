// Debian's Chromium with SwiftShader WebGL, as the e2e tests and the page benchmark launch it.
// Never `npx playwright install`: the browser is /usr/bin/chromium.
export const CHROMIUM_PATH = '/usr/bin/chromium';
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];
