// `airtime audit` on aerial jumps: the figures of the note's table, checked against physics done
// here. The apex follows from the take-off's vertical speed as a ballistic arc, less what air drag
// takes; in a vacuum the flight keeps its angular momentum.
import { describe, expect, it } from 'vitest';
import { loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { auditJump, aerialsAuditLine } from '../web/src/sports/aerials/audit';
import { loadMotion, newCore } from './helpers';

const G = 9.81;

describe('the aerials audit', async () => {
  const bundle = await loadSceneBundle(nodeReader, 'aerials-site');
  const core = await newCore(bundle);

  it('reads the bL preset: take-off speed, an apex the ballistic arc explains, and the landing', () => {
    const row = auditJump(core, bundle, loadMotion('motions/aerial-bL.json'));
    expect(row.verdict!.code).toBe('bL');
    const ballistic = row.takeoffRise ** 2 / (2 * G);
    // Drag only lowers the apex, and at these speeds by a few per cent.
    expect(row.apex).toBeLessThan(ballistic);
    expect(row.apex).toBeGreaterThan(0.9 * ballistic);
    expect(row.takeoffSpeed).toBeGreaterThan(row.takeoffRise);
    expect(aerialsAuditLine('bL', row)).toMatch(/^\| bL \| bL \| \d+\.\d m\/s \| \d\.\d\d s \| .* \| \d+\.\d BW \| landed \|$/);
    expect(aerialsAuditLine('bL', row)).toContain(`| ${row.verdict!.airtime.toFixed(2)} s |`);
  });

  it('in a vacuum, holds the angular momentum of the flight within 1 %', async () => {
    const vacuum = { ...bundle, scene: { ...bundle.scene, air: undefined } };
    const row = auditJump(await newCore(vacuum), vacuum, loadMotion('motions/aerial-bL.json'));
    expect(row.verdict).not.toBeNull();
    expect(row.momentumDrift).toBeLessThan(0.01);
  });
});
