// The dive judge's samples from a recorded run (the page's Take or runMotion's trajectory), by
// the one sampling rule of sports/record.ts: poses every 10 ms as float32, "on the platform" when
// any body touched the surroundings in the 10 ms before the sample, "in the water" from the core's
// first water contact.
import { sampleRecord, SAMPLE_STRIDE, type RunRecord } from '../record';
import type { JudgeSample } from './diveJudge';

export const JUDGE_STRIDE = SAMPLE_STRIDE;

export function judgeSamples(run: RunRecord, firstWaterTouch: number | undefined): JudgeSample[] {
  return sampleRecord(run).map((s) => ({
    t: s.t,
    onPlatform: s.touching !== 0,
    inWater: firstWaterTouch !== undefined && s.t >= firstWaterTouch,
    bodies: s.bodies,
  }));
}
