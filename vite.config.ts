// The app lives in web/ (index.html, src/); model files are served from public/ as /models/...
import { defineConfig } from 'vitest/config';

export default defineConfig({
  root: 'web',
  publicDir: '../public',
  base: './',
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
  preview: { host: '127.0.0.1', port: 4173, strictPort: true },
  test: {
    root: '.',
    include: ['tests/**/*.test.ts'],
    testTimeout: 60_000,
  },
});
