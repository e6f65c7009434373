// The app lives in web/ (index.html, src/); model files are served from public/ as /models/...
import { defineConfig, type Plugin } from 'vitest/config';
import { VitePWA } from 'vite-plugin-pwa';
import { CONTENT_SECURITY_POLICY } from './web/src/csp.ts';

/** Writes the Content-Security-Policy into the built index.html (the dev server keeps Vite's inline client). */
function contentSecurityPolicy(): Plugin {
  return {
    name: 'airtime-csp',
    apply: 'build',
    transformIndexHtml: () => [{ tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY }, injectTo: 'head-prepend' }],
  };
}

export default defineConfig({
  root: 'web',
  publicDir: '../public',
  base: './',
  plugins: [
    contentSecurityPolicy(),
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
