// `airtime bench`'s overlay figures: what the page's physics overlays cost, measured headless on
// the first scene's benchmark motion with every overlay on. The probe run (the take simulated again with the
// core's probe on, as the page's pool worker does) and the overlay track, once per take; then the
// per-frame update of every overlay (centre of mass, parabola, momentum, onion skins, contacts,
// balance, stabilizer) at each 60 Hz frame of the take, its median, 95th percentile and maximum.
// three.js's objects are moved exactly as in the page; drawing them is the GPU's and not here.
import { overlayTrack } from '../analysis/overlays';
import { probeTrack, trunkOf } from '../analysis/probeTrack';
import type { Motion } from '../model/motion';
import { Figure } from '../render/Figure';
import { OnionSkins } from '../render/OnionSkins';
import { PhysicsOverlays } from '../render/PhysicsOverlays';
import { ProbeOverlays } from '../render/ProbeOverlays';
import { durationSteps } from '../sim/runMotion';
import type { SimCore } from '../sim/SimCore';
import { Take } from '../sim/Take';
import { costSoFarOf } from '../sports';

export function benchOverlays(core: SimCore, motion: Motion) {
  const bundle = core.bundle;
  const take = new Take(core, durationSteps(core, motion));
  take.simulate(motion.events);
  let t0 = performance.now();
  const track = overlayTrack(bundle, take.record());
  const overlayTrackMs = performance.now() - t0;
  const trunk = trunkOf(bundle.character);
  probeTrack(core, motion, trunk, costSoFarOf); // warm-up
  const probeMs: number[] = [];
  let probe = probeTrack(core, motion, trunk, costSoFarOf);
  for (let i = 0; i < 3; i++) {
    t0 = performance.now();
    probe = probeTrack(core, motion, trunk, costSoFarOf);
    probeMs.push(performance.now() - t0);
  }
  probeMs.sort((a, b) => a - b);
  const physics = new PhysicsOverlays(), probes = new ProbeOverlays(), onions = new OnionSkins();
  onions.build(bundle.character, new Figure(bundle.character, 'segment'));
  physics.setTrack(track);
  physics.setFlags({ com: true, parabola: true, momentum: true, onion: true });
  probes.setTrack(probe);
  probes.setFlags({ contacts: true, balance: true, edge: true });
  const end = take.length * core.dt, frames: number[] = [];
  for (let pass = 0; pass < 6; pass++)
    for (let t = 0; t <= end; t += 1 / 60) {
      const f0 = performance.now();
      physics.showAt(t);
      probes.showAt(t);
      onions.showAt(track, t);
      if (pass > 0) frames.push(performance.now() - f0); // the first pass warms up
    }
  frames.sort((a, b) => a - b);
  const q = (f: number) => Number((frames[Math.min(frames.length - 1, Math.floor(f * frames.length))] * 1000).toFixed(1));
  return {
    overlayTrackMs: Number(overlayTrackMs.toFixed(1)),
    probeRunMs: Number(probeMs[1].toFixed(1)),
    frameUpdateMicroseconds: { median: q(0.5), p95: q(0.95), max: q(1) },
    frames: frames.length,
  };
}
