// The gamepad ride's side of the page (a palette with channels): the input devices (pad,
// keys, touch sticks), the controls' help and calibration readout, and the rule of when the page
// drives the take. While the take plays and nobody touches a control it is a replay of what the
// take holds; the first stick moved or button pressed takes over: from then on, until the page
// stops playing, every step request carries the sticks and the take goes on live from there (the
// worker cuts a replay at the playhead). Buttons are palette presses, recorded like clicks.
import type { PaletteDef } from '../model/palette';
import { InputDevices } from '../input/InputDevices';
import { hasInput, type RideControls } from '../input/rideControls';
import { ControlsHelp } from '../ui/ControlsHelp';
import { TouchSticks } from '../ui/TouchSticks';

/** Which control drives which palette channel (palettes/ride.json's channel ids). */
const CHANNEL_INPUT: Readonly<Record<string, keyof RideControls>> = { lean: 'lean', 'crouch-height': 'crouch', bend: 'bend', twist: 'twist' };

export interface RideHost {
  /** A button press: the palette action at the playhead, live while playing (EditCommands.press). */
  press(action: string, x: number, y: number): void;
  /** The page stopped driving: fetch the take's control track for Save and Share. */
  stoppedDriving(): void;
}

export class RideMode {
  readonly devices: InputDevices;
  private readonly sticks: TouchSticks;
  private readonly help: ControlsHelp;
  /** The channels' values by the palette's order, rewritten each frame (sent with step requests). */
  readonly values: Float64Array;
  private readonly inputs: (keyof RideControls | undefined)[];
  /** The page is driving the take (see the file's comment). */
  driving = false;

  static supports(palette: PaletteDef): boolean {
    return palette.channels.length > 0;
  }

  constructor(palette: PaletteDef, viewport: HTMLElement, panel: HTMLElement, private readonly host: RideHost) {
    this.devices = new InputDevices();
    this.sticks = new TouchSticks(viewport, this.devices);
    this.help = new ControlsHelp(panel);
    this.values = new Float64Array(palette.channels.length);
    this.inputs = palette.channels.map((c) => CHANNEL_INPUT[c.id]);
  }

  /** Once per animation frame: reads the devices; `live` is whether the take is playing. */
  frame(nowMs: number, live: boolean): void {
    const d = this.devices;
    d.poll(nowMs);
    this.help.update(d);
    const c = d.controls;
    for (let i = 0; i < this.values.length; i++) {
      const input = this.inputs[i];
      this.values[i] = input ? c[input] : 0;
    }
    const presses = d.drainPresses();
    if (!live) {
      if (this.driving) {
        this.driving = false;
        this.host.stoppedDriving();
      }
      return;
    }
    if (!this.driving && (hasInput(c) || presses.length > 0)) this.driving = true;
    for (const p of presses) this.host.press(p.action, 0.5, p.y);
  }

  /** The sticks to send with this frame's step request, or undefined while replaying. */
  get controls(): Float64Array | undefined {
    return this.driving ? this.values : undefined;
  }

  dispose(): void {
    this.devices.dispose();
    this.sticks.dispose();
    this.help.root.remove();
  }
}
