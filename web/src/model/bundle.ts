// Loads a scene with its character and palette from public/models/, through a reader that works
// in Node (the file system) and in the browser (fetch), and validates the three together.
import { parseCharacter, type CharacterDef } from './character';
import { ModelError, readDocument } from './check';
import { checkPlacements, parsePalette, type PaletteDef } from './palette';
import { checkSceneAgainstCharacter, parseScene, type SceneDef } from './scene';
import { INDEX_FORMAT, IndexFile } from './schema/modelIndex';

/** Reads a file under public/models/ by its path relative to that folder. */
export type ModelReader = (path: string) => Promise<string>;

export interface SceneBundle {
  scene: SceneDef;
  character: CharacterDef;
  palette: PaletteDef;
}

/** The index as its file gives it. A scene's `sport` repeats the scene file's, so the gallery can
 *  read every preset's code before any scene loads; `bench` is what `airtime bench` times. */
export type ModelIndex = Omit<IndexFile, 'format' | 'version'>;

export const INDEX_FILE = 'index.json';

export async function loadIndex(read: ModelReader): Promise<ModelIndex> {
  const doc = readDocument(INDEX_FILE, await read(INDEX_FILE), IndexFile, INDEX_FORMAT, 1);
  return {
    scenes: doc.scenes.map((s) => ({
      id: s.id, file: s.file, name: s.name, sport: s.sport,
      bench: s.bench && { motion: s.bench.motion, realtimeTarget: s.bench.realtimeTarget },
    })),
    motions: doc.motions.map((m) => ({ file: m.file, scene: m.scene, name: m.name, code: m.code })),
  };
}

export async function loadSceneBundle(read: ModelReader, sceneId: string, index?: ModelIndex): Promise<SceneBundle> {
  const idx = index ?? (await loadIndex(read));
  const entry = idx.scenes.find((s) => s.id === sceneId);
  if (!entry) throw new ModelError(INDEX_FILE, 'scenes', `no scene "${sceneId}" (scenes: ${idx.scenes.map((s) => s.id).join(', ')})`);
  const scene = parseScene(entry.file, await read(entry.file));
  if (scene.id !== sceneId) throw new ModelError(entry.file, 'id', `is "${scene.id}", but the index lists it as "${sceneId}"`);
  if (scene.sport !== entry.sport) throw new ModelError(entry.file, 'sport', `is "${scene.sport}", but the index lists the scene as "${entry.sport}"`);
  const character = parseCharacter(scene.character, await read(scene.character));
  checkSceneAgainstCharacter(entry.file, scene, character);
  const palette = parsePalette(scene.palette, await read(scene.palette), character);
  checkPlacements(scene.palette, palette, scene.placements);
  palette.actions.forEach((a, i) => {
    if (a.stabilizer && !scene.stabilizer) throw new ModelError(scene.palette, `actions[${i}].stabilizer`, `turns the stabilizer on, but scene "${scene.id}" has none`);
  });
  return { scene, character, palette };
}
