// Loads a scene with its character and palette from public/models/, through a reader that works
// in Node (the file system) and in the browser (fetch), and validates the three together.
import { parseCharacter, type CharacterDef } from './character';
import { Field, ModelError, parseJson } from './check';
import { checkPlacements, parsePalette, type PaletteDef } from './palette';
import { checkSceneAgainstCharacter, parseScene, type SceneDef } from './scene';

/** Reads a file under public/models/ by its path relative to that folder. */
export type ModelReader = (path: string) => Promise<string>;

export interface SceneBundle {
  scene: SceneDef;
  character: CharacterDef;
  palette: PaletteDef;
}

export interface ModelIndex {
  /** `sport` repeats the scene file's, so the gallery can read every preset's code before any scene loads. */
  scenes: { id: string; file: string; name: string; sport: string; bench?: { motion: string; realtimeTarget: number } }[];
  motions: { file: string; scene: string; name: string; code?: string }[];
}

export const INDEX_FILE = 'index.json';

export async function loadIndex(read: ModelReader): Promise<ModelIndex> {
  const root = parseJson(INDEX_FILE, await read(INDEX_FILE));
  root.header('airtime-index', 1);
  root.object(['format', 'version', 'scenes', 'motions']);
  const scenes = root.get('scenes').array(1).map((f) => {
    f.object(['id', 'file', 'name', 'sport', 'bench']);
    const bf = f.opt('bench')?.object(['motion', 'realtimeTarget']);
    return {
      id: f.get('id').string(), file: f.get('file').string(), name: f.get('name').string(), sport: f.get('sport').string(40),
      // `airtime bench` times the scene with this motion and holds it to this real-time factor.
      bench: bf && { motion: bf.get('motion').string(), realtimeTarget: bf.get('realtimeTarget').number(1, 10000) },
    };
  });
  const motions = root.get('motions').array().map((f: Field) => {
    f.object(['file', 'scene', 'name', 'code']);
    return { file: f.get('file').string(), scene: f.get('scene').string(), name: f.get('name').string(), code: f.opt('code')?.string() };
  });
  return { scenes, motions };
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
  return { scene, character, palette };
}
