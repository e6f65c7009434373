// The app lives in web/ (index.html, src/); model files are served from public/ as /models/...
import { defineConfig, type Plugin } from 'vitest/config';
import { VitePWA } from 'vite-plugin-pwa';
import { gzipSync } from 'node:zlib';
import { CONTENT_SECURITY_POLICY } from './web/src/csp.ts';

/** Writes the Content-Security-Policy into the built index.html (the dev server keeps Vite's inline client). */
function contentSecurityPolicy(): Plugin {
  return {
    name: 'airtime-csp',
    apply: 'build',
    transformIndexHtml: () => [{ tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY }, injectTo: 'head-prepend' }],
  };
}

/**
 * Gzipped sizes (kB) of what a first visit loads, as recorded on 2026-12-14: the page's own chunk,
 * the 3D view's (three.js, loaded beside the models) and the simulation's wasm. The build fails
 * when one grows more than 10 % past its figure: a value imported from render/ into the page's
 * chunk, for one, pulls all of three.js in with it. Lower a figure when a change shrinks it.
 */
const SIZE_BUDGET_KB: Record<string, number> = { index: 100.8, SceneView: 96.6, airtime_sim: 166.0 };

function sizeBudget(): Plugin {
  return {
    name: 'airtime-size-budget',
    apply: 'build',
    generateBundle(_options, bundle) {
      const over: string[] = [];
      for (const [name, budget] of Object.entries(SIZE_BUDGET_KB)) {
        const file = Object.values(bundle).find((b) => b.fileName.startsWith(`assets/${name}-`) && /\.(js|wasm)$/.test(b.fileName));
        if (!file) {
          over.push(`${name}: not in the build`);
          continue;
        }
        const bytes = file.type === 'chunk' ? Buffer.from(file.code) : Buffer.from(file.source as Uint8Array);
        const kb = gzipSync(bytes, { level: 9 }).length / 1000;
        if (kb > budget * 1.1) over.push(`${name}: ${kb.toFixed(1)} kB gzipped, over 110 % of its ${budget} kB`);
      }
      if (over.length) this.error(`size budget (vite.config.ts): ${over.join('; ')}`);
    },
  };
}

export default defineConfig({
  root: 'web',
  publicDir: '../public',
  base: './',
  plugins: [
    contentSecurityPolicy(),
    sizeBudget(),
    // Offline and installable (a web app manifest and a Workbox service worker): the app, the wasm,
    // the workers and every model file are cached on the first visit, so every feature works with
    // the network gone. registerSW.js is a file, not an inline script (the CSP allows no inline).
    VitePWA({
      registerType: 'autoUpdate',
      injectRegister: 'script',
      manifest: {
        name: 'Airtime',
        short_name: 'Airtime',
        description: 'Author and play physically simulated dives, aerial ski jumps and snowboard runs in the browser.',
        theme_color: '#0e1117',
        background_color: '#0e1117',
        display: 'standalone',
        icons: [{ src: 'icon.svg', sizes: 'any', type: 'image/svg+xml', purpose: 'any' }],
      },
      workbox: {
        globPatterns: ['**/*.{js,css,html,wasm,json,svg}'],
        maximumFileSizeToCacheInBytes: 8 * 1024 * 1024,
        cleanupOutdatedCaches: true,
      },
    }),
  ],
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    target: 'es2022',
    // Source maps beside the bundles (not precached): stack traces and profiles name the sources.
    sourcemap: true,
    // three.js alone is ~500 kB minified; one chunk for the app is fine for a tool like this.
    chunkSizeWarningLimit: 900,
  },
  // Module workers: the default 'iife' format cannot import the ES-module simulation glue.
  worker: { format: 'es' },
  server: { host: '127.0.0.1', port: 5173, strictPort: true },
  // The same policy as a header: it also governs the workers' scripts.
  preview: { host: '127.0.0.1', port: 4173, strictPort: true, headers: { 'Content-Security-Policy': CONTENT_SECURITY_POLICY } },
  test: {
    root: '.',
    include: ['tests/**/*.test.ts'],
    testTimeout: 60_000,
  },
});
