// Records the 3D view as WebM (MediaRecorder on a canvas's stream): each drawn frame is copied, with
// an optional caption band, onto a 2D canvas of the view's size, right after the view draws it (a
// WebGL canvas keeps its picture only until the frame is shown).
export class VideoRecorder {
  private readonly canvas = document.createElement('canvas');
  private readonly ctx: CanvasRenderingContext2D;
  private readonly recorder: MediaRecorder;
  private readonly chunks: Blob[] = [];

  constructor(private readonly source: HTMLCanvasElement, private readonly caption: string | null) {
    this.canvas.width = source.width;
    this.canvas.height = source.height;
    const ctx = this.canvas.getContext('2d');
    if (!ctx) throw new Error('this browser cannot draw the video\'s frames');
    this.ctx = ctx;
    if (typeof MediaRecorder === 'undefined') throw new Error('this browser cannot record video (no MediaRecorder)');
    const type = ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm'].find((t) => MediaRecorder.isTypeSupported(t));
    if (!type) throw new Error('this browser cannot record WebM video');
    this.recorder = new MediaRecorder(this.canvas.captureStream(30), { mimeType: type, videoBitsPerSecond: 6_000_000 });
    this.recorder.ondataavailable = (ev) => {
      if (ev.data.size > 0) this.chunks.push(ev.data);
    };
  }

  start(): void {
    this.frame();
    this.recorder.start(250);
  }

  /** Copies the view's frame just drawn (call it right after the draw). */
  frame(): void {
    const { ctx, canvas: c } = this;
    ctx.drawImage(this.source, 0, 0, c.width, c.height);
    if (!this.caption) return;
    const size = Math.max(14, Math.round(c.height / 28));
    ctx.fillStyle = 'rgba(13, 17, 23, 0.72)';
    ctx.fillRect(0, c.height - 2.2 * size, c.width, 2.2 * size);
    ctx.fillStyle = '#f4f6fa';
    ctx.font = `600 ${size}px system-ui, sans-serif`;
    ctx.textBaseline = 'middle';
    ctx.fillText(this.caption, size * 0.8, c.height - 1.1 * size, c.width - 1.6 * size);
  }

  /** Stops and gives the video. */
  stop(): Promise<Blob> {
    return new Promise((resolve) => {
      this.recorder.onstop = () => resolve(new Blob(this.chunks, { type: this.recorder.mimeType.split(';')[0] }));
      this.recorder.stop();
    });
  }
}
