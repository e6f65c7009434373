// Reads model files from public/models/ in Node (CLI and tests).
import { readFile } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import type { ModelReader } from './bundle';

export const MODELS_DIR = fileURLToPath(new URL('../../../public/models/', import.meta.url));

export const nodeReader: ModelReader = async (path) => {
  if (path.includes('..')) throw new Error(`${path}: model paths stay inside public/models/`);
  try {
    return await readFile(MODELS_DIR + path, 'utf8');
  } catch {
    throw new Error(`${path}: no such model file under public/models/`);
  }
};
