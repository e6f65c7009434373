// The "Find me a …" section: a stunt's code, a time budget, and where to start (the nearest preset,
// or the take on screen). The search runs on a pool worker (sports/find.ts); the section shows its
// progress and the best candidate so far, can be cancelled, and loads what it finds as a normal,
// editable take.
import type { SceneBundle } from '../model/bundle';
import type { Motion } from '../model/motion';
import { sportOf } from '../sports';
import { CancelledError, type OptimizerPool } from './OptimizerPool';
import type { PageView } from './PageView';
import { errText } from './Persistence';

export interface FindHost {
  bundle(): SceneBundle | null;
  currentMotion(): Motion;
  readonly modelsBase: string;
  /** The scene's presets with their codes (the search's possible starts). */
  presets(sceneId: string): Promise<{ code?: string; motion: Motion }[]>;
  /** Loads the found motion as the take. */
  open(motion: Motion, note: string): Promise<void>;
}

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

export class FindPanel {
  private readonly code = $<HTMLInputElement>('find-code');
  private readonly budget = $<HTMLInputElement>('find-budget');
  private readonly fromTake = $<HTMLInputElement>('find-from-take');
  private readonly button = $<HTMLButtonElement>('btn-find');
  private readonly cancel = $<HTMLButtonElement>('btn-find-cancel');
  private readonly row = $('find-progress-row');
  private readonly bar = $<HTMLProgressElement>('find-progress');
  private readonly text = $('find-progress-text');
  private readonly result = $('find-result');
  private running = false;

  constructor(private readonly page: PageView, private readonly pool: OptimizerPool, private readonly host: FindHost) {
    this.button.addEventListener('click', () => void this.run());
    this.code.addEventListener('keydown', (ev) => {
      if (ev.key === 'Enter') void this.run();
    });
    this.code.addEventListener('input', () => this.update());
    this.cancel.addEventListener('click', () => this.pool.cancel());
    this.update();
  }

  /** Find is possible with a scene whose sport can name stunts, a code, and nothing running. */
  update(): void {
    const bundle = this.host.bundle();
    const sport = bundle ? sportOf(bundle) : undefined;
    const section = this.button.closest('section');
    if (section) section.hidden = !sport?.findTarget;
    this.button.disabled = this.running || !this.code.value.trim();
  }

  private async run(): Promise<void> {
    const bundle = this.host.bundle();
    const sport = bundle ? sportOf(bundle) : undefined;
    if (this.running || !bundle || !sport?.findTarget) return;
    const code = this.code.value.trim();
    const target = sport.findTarget(code);
    if (!target) {
      this.result.textContent = `“${code}” is not a code the ${bundle.scene.sport} judge names.`;
      return;
    }
    const budget = Math.min(900, Math.max(5, Number(this.budget.value) || 60));
    // From the take on screen when asked, or when no preset of the scene is a start for this code.
    const seeds = this.fromTake.checked ? [] : target.seed(await this.host.presets(bundle.scene.id));
    const starts = seeds.length ? seeds : [this.host.currentMotion()];
    if (starts[0].events.length === 0) {
      this.result.textContent = this.fromTake.checked
        ? 'Nothing to start from: press a take first, or leave “from this take” off.'
        : `No preset of this scene is a start for ${target.code}: press a take (a run that reaches the wall) and search from it.`;
      return;
    }
    this.running = true;
    this.update();
    this.row.hidden = false;
    this.bar.value = 0;
    this.text.textContent = 'starting…';
    this.result.textContent = `Searching for ${target.code} from ${this.fromTake.checked ? 'this take' : 'the nearest preset'}…`;
    const began = performance.now();
    const clock = setInterval(() => (this.bar.value = Math.min(1, (performance.now() - began) / 1000 / budget)), 250);
    try {
      const r = await this.pool.find({ sceneId: bundle.scene.id, modelsBase: this.host.modelsBase, code: target.code, starts, budget, seed: 1 }, (p) => {
        this.text.textContent = `${p.evaluations} runs, ${p.seconds.toFixed(0)} s`;
        this.result.textContent = `Best so far: ${p.summary ?? 'no verdict'}`;
      });
      const how = `${r.evaluations} runs in ${r.seconds.toFixed(1)} s`;
      if (r.found) {
        await this.host.open({ ...r.motion, name: `${target.code} (found)` }, `Found ${target.code} (${how}): ${r.summary}. It is a normal take: edit, save or share it.`);
        this.result.textContent = `Found ${target.code}: ${r.summary} (${how}).`;
      } else this.result.textContent = `Not found in ${budget} s (${how}). The nearest: ${r.summary ?? 'no verdict'}. Try a longer budget, or start from a take that is closer.`;
    } catch (err) {
      this.result.textContent = err instanceof CancelledError ? 'Search cancelled; the take is unchanged.' : `${errText(err)}.`;
    } finally {
      clearInterval(clock);
      this.running = false;
      this.row.hidden = true;
      this.update();
      this.page.say(this.result.textContent ?? '');
    }
  }
}
