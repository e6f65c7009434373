// The app lives in web/ (index.html, src/); model files are served from public/ as /models/...
import { defineConfig, type Plugin } from 'vitest/config';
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
  plugins: [contentSecurityPolicy()],
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    target: 'es2022',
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
