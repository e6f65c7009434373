// The tracks an edged body leaves in the snow (analysis/edgeTracks.ts), from a hand-made record of
// the snowboarder's board: one polyline per stretch on the snow, each point under the lower edge.
import { describe, expect, it } from 'vitest';
import { edgeTracks } from '../web/src/analysis/edgeTracks';
import { loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import type { RunRecord } from '../web/src/sim/runRecord';
import { RAD } from './helpers';

describe('edge tracks', () => {
  it('follow the lower edge while the board touches, one line per stretch on the snow', async () => {
    const bundle = await loadSceneBundle(nodeReader, 'halfpipe-18ft');
    const board = bundle.character.bodyIndex('board');
    const n = bundle.character.bodies.length;
    // Rolled 20 degrees about its long axis (X): its up tips toward +Z, so the +Z (toe) edge is the lower.
    const roll = 20 * RAD;
    const q = [Math.sin(roll / 2), 0, 0, Math.cos(roll / 2)];
    const record: RunRecord = {
      dt: 0.002, steps: 300, bodyCount: n, stride: 7,
      pose: (k) => {
        const p = new Float32Array(n * 7);
        p.set([k * 0.01, 1, 0, ...q], board * 7);
        return p;
      },
      // On the snow for steps 1-100 and 201-300, in the air between.
      touching: (k) => (k <= 100 || k > 200 ? 1 << board : 0),
    };
    const tracks = edgeTracks(bundle, record);
    expect(tracks.map((l) => l.points.length / 3)).toEqual([20, 20]);
    // Each stretch starts at its first 10 ms sample on the snow.
    expect(tracks.map((l) => [l.start, l.every].map((v) => Number(v.toFixed(9))))).toEqual([[0.01, 0.01], [0.41, 0.01]]);
    const first = tracks[0].points;
    // Every 10 ms (5 steps): the first point is at step 5, under the centre (x 0.05).
    expect(first[0]).toBeCloseTo(0.05, 5);
    // Half the board's 0.02 m thickness down its up axis, half its 0.25 m width along the toe side.
    expect(first[1]).toBeCloseTo(1 - 0.01 * Math.cos(roll) - 0.125 * Math.sin(roll), 5);
    expect(first[2]).toBeCloseTo(-0.01 * Math.sin(roll) + 0.125 * Math.cos(roll), 5);
    expect(tracks[1].points[0]).toBeCloseTo(2.05, 5);
  });

  it('are none in a scene without an edge model', async () => {
    const bundle = await loadSceneBundle(nodeReader, 'aerials-site');
    const record: RunRecord = { dt: 0.002, steps: 50, bodyCount: bundle.character.bodies.length, stride: 7, pose: () => new Float32Array(15 * 7), touching: () => ~0 };
    expect(edgeTracks(bundle, record)).toEqual([]);
  });
});
