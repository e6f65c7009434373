// The Export panel: the take simulated again from its motion on a pool worker (as the CLI's
// `sim --trajectory` does), then written as glTF, BVH, the trajectory JSON or CSV; and the view
// recorded as video while the take plays from the start.
import { bvh } from '../exports/bvh';
import { trajectoryCsv, type TrajectoryDoc } from '../exports/trajectory';
import type { SceneBundle } from '../model/bundle';
import type { Motion } from '../model/motion';
import type { OptimizerPool } from './OptimizerPool';
import type { PageView } from './PageView';
import { downloadFile, errText, motionFileName } from './Persistence';

export type ExportFormat = 'gltf' | 'bvh' | 'json' | 'csv' | 'video';

export interface ExportHost {
  currentMotion(): Motion;
  bundle(): SceneBundle | null;
  readonly modelsBase: string;
  /** Plays the take from the start at `speed` and records the view; resolves with the video. */
  recordVideo(speed: number, caption: boolean): Promise<Blob>;
}

export class TakeExports {
  private busy = false;

  constructor(private readonly page: PageView, private readonly pool: OptimizerPool, private readonly host: ExportHost) {
    const el = page.el;
    el.exports.addEventListener('click', () => page.showExports(el.exportPanel.hidden === true));
    for (const b of el.exportPanel.querySelectorAll<HTMLButtonElement>('[data-export]'))
      b.addEventListener('click', () => void this.export(b.dataset.export as ExportFormat));
    document.addEventListener('pointerdown', (ev) => {
      const t = ev.target as Node;
      if (!el.exportPanel.hidden && !el.exportPanel.contains(t) && !el.exports.contains(t)) page.showExports(false);
    });
  }

  private status(text: string): void {
    this.page.el.exportStatus.textContent = text;
  }

  async export(format: ExportFormat): Promise<void> {
    const bundle = this.host.bundle();
    if (this.busy || !bundle) return;
    this.busy = true;
    const motion = this.host.currentMotion();
    const base = motionFileName(motion.name).replace(/\.json$/, '');
    try {
      if (format === 'video') {
        const speed = Number(this.page.el.exportSpeed.value) || 1;
        this.status('recording: the take plays from the start…');
        const video = await this.host.recordVideo(speed, this.page.el.exportCaption.checked);
        this.done(downloadFile(`${base}.webm`, video, video.type));
        return;
      }
      this.status('simulating…');
      const { doc } = await this.pool.trajectory(motion.scene, this.host.modelsBase, motion);
      this.done(await this.write(format, bundle, doc, base, motion.name));
    } catch (err) {
      this.status('');
      this.page.say(`Export: ${errText(err)}. The take is unchanged.`);
    } finally {
      this.busy = false;
    }
  }

  private async write(format: Exclude<ExportFormat, 'video'>, bundle: SceneBundle, doc: TrajectoryDoc, base: string, name: string): Promise<string> {
    if (format === 'json') return downloadFile(`${base}.trajectory.json`, JSON.stringify(doc), 'application/json');
    if (format === 'csv') return downloadFile(`${base}.csv`, trajectoryCsv(doc), 'text/csv');
    if (format === 'bvh') return downloadFile(`${base}.bvh`, bvh(bundle.character, doc), 'text/plain');
    const { takeGltf } = await import('../render/gltfExport');
    return downloadFile(`${base}.gltf`, await takeGltf(bundle.character, doc, name), 'model/gltf+json');
  }

  private done(file: string): void {
    this.status(`saved ${file}`);
    this.page.say(`Exported ${file}.`);
  }
}
