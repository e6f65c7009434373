// ModelReaders for Node (files under public/models/) and the browser (fetch from the site).
import type { ModelReader } from './bundle';

export function fetchReader(base: string): ModelReader {
  return async (path) => {
    const res = await fetch(base + path);
    if (!res.ok) throw new Error(`${path}: could not load (HTTP ${res.status})`);
    return res.text();
  };
}
