// Onion skins: translucent copies of the drawn character at earlier poses (ONION_STEP_S, 2
// ONION_STEP_S, ... before the playhead), from the overlay track's poses. They share the figure's
// geometry and are built the first time they are shown; showAt() only moves bones.
import { MeshStandardMaterial, type Object3D } from 'three';
import type { OverlayTrack } from '../analysis/overlays';
import type { CharacterDef } from '../model/character';
import { Figure } from './Figure';

const ONION_SKINS = 4;
const ONION_STEP_S = 0.2;

export class OnionSkins {
  private skins: Figure[] = [];
  private readonly material = new MeshStandardMaterial({ color: '#dfe8f5', roughness: 0.6, transparent: true, opacity: 0.3, depthWrite: false });
  private shownAt = NaN;

  /** Builds the skins over `figure`'s geometry (once per scene); returns the objects to add to the scene. */
  build(character: CharacterDef, figure: Figure): Object3D[] {
    if (this.skins.length) return [];
    for (let k = 0; k < ONION_SKINS; k++) {
      const f = new Figure(character, 'onion', { material: this.material, geometry: figure.skin.geometry });
      f.skin.name = `onion:${k}`;
      f.skin.renderOrder = 2;
      f.visible = false;
      this.skins.push(f);
    }
    return this.skins.flatMap((f) => f.objects);
  }

  get built(): boolean {
    return this.skins.length > 0;
  }

  /** How many are drawn now. */
  get shown(): number {
    return this.skins.filter((f) => f.skin.visible).length;
  }

  hide(): void {
    for (const f of this.skins) f.visible = false;
    this.shownAt = NaN;
  }

  /** Poses the skins before take time t (those before the take's start hidden); returns whether anything changed. */
  showAt(track: OverlayTrack, t: number): boolean {
    if (t === this.shownAt) return false;
    this.shownAt = t;
    const count = track.poses.length / (7 * track.bodies);
    this.skins.forEach((f, k) => {
      const j = Math.round((t - (k + 1) * ONION_STEP_S) / track.poseEvery);
      f.visible = j >= 0 && j < count;
      if (f.visible) f.poseAt(track.poses, j);
    });
    return true;
  }

  /** Removes the skins (their geometry is the figure's, not theirs to dispose). */
  dispose(): Object3D[] {
    const objects = this.skins.flatMap((f) => f.objects);
    for (const f of this.skins) f.dispose();
    this.skins = [];
    this.shownAt = NaN;
    return objects;
  }
}
