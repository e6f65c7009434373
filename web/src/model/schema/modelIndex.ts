// The models index (public/models/index.json): the scenes and the preset motions the app and the
// CLI offer, each by its path under public/models/.
import { Type, type Static } from '@sinclair/typebox';
import { header, Strict, Text } from './common';

export const INDEX_FORMAT = 'airtime-index';

export const IndexScene = Strict({
  id: Text(200, { description: 'The scene\'s id, as its file says.' }),
  file: Text(200, { description: 'Path under public/models/, e.g. "scenes/<id>.json".' }),
  name: Text(200, { description: 'Shown in the Scene list.' }),
  sport: Text(40, { description: 'Repeats the scene file\'s sport, so the gallery can read every preset\'s code before any scene loads.' }),
  bench: Type.Optional(Strict({
    motion: Text(200, { description: 'A motion file that `airtime bench` times on this scene.' }),
    realtimeTarget: Type.Number({ minimum: 1, maximum: 10000, description: 'The real-time factor the bench holds it to.' }),
  })),
});

export const IndexMotion = Strict({
  file: Text(200, { description: 'Path under public/models/ of a motion file.' }),
  scene: Text(200, { description: 'The id of the scene it runs on.' }),
  name: Text(200, { description: 'Shown in the gallery.' }),
  code: Type.Optional(Text(200, { description: 'The sport module\'s code for it, as its gallery reads it.' })),
});

export const IndexFile = Strict({
  ...header(INDEX_FORMAT, 1),
  scenes: Type.Array(IndexScene, { minItems: 1 }),
  motions: Type.Array(IndexMotion),
}, {
  title: 'Airtime models index',
  description: 'The scenes and preset motions under public/models/ (web/src/model/bundle.ts, loadIndex).',
});

export type IndexFile = Static<typeof IndexFile>;
