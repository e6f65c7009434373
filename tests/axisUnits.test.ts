// The palette buttons' tooltips give each axis in its real units, from the palette files.
import { describe, expect, it } from 'vitest';
import { parsePalette } from '../web/src/model/palette';
import { parseCharacter } from '../web/src/model/character';
import { axisUnits } from '../web/src/ui/axisUnits';
import { readModel } from './helpers';

const palette = (file: string, character: string) =>
  parsePalette(`palettes/${file}`, readModel(`palettes/${file}`), parseCharacter(`characters/${character}`, readModel(`characters/${character}`)));

describe('axis units', () => {
  it('reads dofs (left and right as one), balance, duration and the start in their units', () => {
    const diving = palette('diving.json', 'diver.json');
    const stand = diving.action('stand-forward')!;
    expect(axisUnits(stand.y)).toBe('arm position: shoulder flex 0–180°');
    expect(axisUnits(stand.x)).toBe('target c.o.m. position: centre of mass −0.09–0.25 m forward of the feet');
    const aerials = palette('aerials.json', 'skier.json');
    expect(axisUnits(aerials.action('start-big')!.x)).toBe('start position: start 40–0 m down the run');
    const landing = aerials.action('landing')!;
    expect(`${axisUnits(landing.x)} ${axisUnits(landing.y)}`).toMatch(/servo gains ×[\d.]+–[\d.]+ on /);
    const ride = palette('ride.json', 'snowboarder.json');
    expect(axisUnits(ride.action('crouch')!.y)).toBe('time to reach pose: 0.05–0.4 s to reach the pose');
    expect(axisUnits(ride.action('crouch')!.x)).toBe('–');
  });
});
