// detmath's sine and cosine: within an ulp or two of the engine's, and built only from operations
// IEEE 754 fixes, so the browser and Node agree to the bit (Math.sin does not: e2e/aerials.spec.ts
// plays a profile-drawn scene to the CLI's hash).
import { describe, expect, it } from 'vitest';
import { detCos, detSin } from '../web/src/model/detmath';

describe('deterministic sine and cosine', () => {
  it('match Math.sin and Math.cos to about an ulp over several turns', () => {
    let worst = 0;
    for (let i = 0; i <= 20000; i++) {
      const x = -20 + i * 0.002 + 1e-9 * i;
      worst = Math.max(worst, Math.abs(detSin(x) - Math.sin(x)), Math.abs(detCos(x) - Math.cos(x)));
    }
    expect(worst).toBeLessThan(4e-16);
  });

  it('are exact where the answer is', () => {
    expect(detSin(0)).toBe(0);
    expect(detCos(0)).toBe(1);
    expect(detSin(Math.PI / 2)).toBe(1);
    expect(detCos(Math.PI)).toBe(-1);
    expect(detSin(-Math.PI / 2)).toBe(-1);
  });
});
