// The gamepad snowboarder's HUD: the ride judge's tracker fed the take's record sample by sample
// as the playhead moves (the judges' 10 ms samples, sampled as sports/record.ts samples, so the
// HUD reads what the verdict will), its lines rewritten only when what they show changes.
import type { SceneBundle } from '../../model/bundle';
import { SAMPLE_DT, type RunRecord } from '../record';
import type { HudItem, LiveReadout } from '../sport';
import { halfpipeName } from '../halfpipe/halfpipeJudge';
import { RIDE_RULES, RideTracker, rideInfo, spinOf } from './rideJudge';

export function rideReadout(bundle: SceneBundle): LiveReadout {
  const info = rideInfo(bundle);
  const tracker = new RideTracker(info);
  const total = info.gates?.length ?? 0;
  const item = (label: string): HudItem => ({ label, value: '' });
  const speed = item('speed'), air = item('airtime'), spin = item('spin'), trick = item('last trick'), gates = item('gates'), time = item('time'), fallen = item('fallen');
  const lines: HudItem[] = [];
  // What each line shows now, in its displayed unit (NaN: not yet written).
  const shown = { speed: NaN, air: NaN, spin: NaN, trick: NaN, gates: NaN, time: NaN };
  let lastStep = -1;

  const restart = () => {
    tracker.reset();
    lines.length = 0;
    lines.push(speed, air, spin, trick, ...(info.gates ? [gates] : []), time);
    for (const k of Object.keys(shown) as (keyof typeof shown)[]) shown[k] = NaN;
    lastStep = -1;
  };
  restart();

  return {
    update(record: RunRecord, step: number) {
      if (step < lastStep) restart();
      lastStep = step;
      const every = Math.max(1, Math.round(SAMPLE_DT / record.dt));
      const end = Math.min(step, record.steps);
      for (let k = tracker.samples * every; k <= end; k += every) {
        let touching = 0;
        for (let s = Math.max(1, k - every + 1); s <= k; s++) touching |= record.touching(s);
        tracker.push(record.pose(k), record.stride, touching, k * record.dt);
      }

      // The flight in progress once it counts as one, else the last one.
      const current = tracker.airborne && tracker.airTime >= RIDE_RULES.minAir - 1e-9;
      const flight = tracker.flights[tracker.flights.length - 1];
      const airtime = current ? tracker.airTime : flight ? flight.airtime : -1;
      const spinDeg = current ? Math.abs(tracker.airSpin) * (180 / Math.PI) : flight ? Math.abs(flight.spinExactDeg) : -1;

      // The last landed or fallen flight, named as the half-pipe judge names tricks (its grab is the
      // verdict's: the HUD keeps no poses to read it from).
      if (tracker.flights.length !== shown.trick) {
        shown.trick = tracker.flights.length;
        const s = flight ? spinOf(flight.spinExactDeg, info.stance) : null;
        trick.value = s ? halfpipeName(s.direction, s.spinDeg, null) : '–';
      }
      const kmh = Math.round(tracker.speed * 3.6);
      if (kmh !== shown.speed) {
        shown.speed = kmh;
        speed.value = `${kmh} km/h`;
      }
      const cs = Math.round(airtime * 100);
      if (cs !== shown.air) {
        shown.air = cs;
        air.value = cs < 0 ? '–' : `${(cs / 100).toFixed(2)} s`;
      }
      const deg = Math.round(spinDeg);
      if (deg !== shown.spin) {
        shown.spin = deg;
        spin.value = deg < 0 ? '–' : `${deg}°`;
      }
      const g = tracker.passed * 1000 + tracker.missed;
      if (g !== shown.gates) {
        shown.gates = g;
        gates.value = `${tracker.passed}/${tracker.missed} of ${total}`;
      }
      const ds = Math.round(step * record.dt * 10);
      if (ds !== shown.time) {
        shown.time = ds;
        time.value = `${(ds / 10).toFixed(1)} s`;
      }
      if (tracker.fall && lines[lines.length - 1] !== fallen) {
        fallen.value = `${tracker.fall.t.toFixed(1)} s, ${info.names[tracker.fall.body]}`;
        lines.push(fallen);
      }
    },
    read: () => lines,
  };
}
