/** Below this level (dB, every bin) the output counts as silent and the spectrum stops redrawing. */
const SILENT_DB = -110;
/** Redraw at most this often (ms): a 2D-canvas redraw is CPU time on a software rasteriser. */
const INTERVAL_MS = 33;

/**
 * Live spectrum of what is playing (AnalyserNode magnitudes in dB, drawn on a canvas, log
 * frequency axis). Redrawn at most ~30 times a second and only while something sounds: once
 * the output is silent it draws one last (flat) frame and reports idle, so the viewer's
 * render-on-demand loop can stop. `draw` allocates nothing after the first call.
 */
export class Spectrum {
  private data: Float32Array<ArrayBuffer> = new Float32Array(1024);
  private readonly g: CanvasRenderingContext2D | null;
  private drawnAt = -Infinity;
  private silentShown = false;
  private holdUntil = -Infinity;
  /** Redraws since the page loaded. */
  redraws = 0;

  constructor(private readonly canvas: HTMLCanvasElement) {
    this.g = canvas.getContext('2d');
  }

  /** Redraw if due; true while the output is not silent (the caller keeps its loop running). */
  draw(analyser: AnalyserNode | null, now: number): boolean {
    const g = this.g;
    if (!g || !analyser) return false;
    if (now - this.drawnAt < INTERVAL_MS) return true;
    if (this.data.length !== analyser.frequencyBinCount) this.data = new Float32Array(analyser.frequencyBinCount);
    analyser.getFloatFrequencyData(this.data);
    const n = this.data.length;
    let peak = -Infinity;
    for (let i = 0; i < n; i++) if (this.data[i] > peak) peak = this.data[i];
    const silent = !(peak > SILENT_DB);
    if (silent && this.silentShown && now >= this.holdUntil) return false;
    this.silentShown = silent;
    this.drawnAt = now;
    this.redraws++;
    const w = this.canvas.width, h = this.canvas.height;
    g.fillStyle = '#111';
    g.fillRect(0, 0, w, h);
    g.strokeStyle = '#7fd';
    g.beginPath();
    for (let x = 0; x < w; x++) {
      // log-frequency axis from bin 1 to n−1
      const bin = Math.min(n - 1, Math.floor(Math.exp((x / w) * Math.log(n - 1))));
      const db = this.data[bin];
      const y = h - ((Math.max(db, -120) + 120) / 120) * h;
      if (x === 0) g.moveTo(x, y); else g.lineTo(x, y);
    }
    g.stroke();
    return !silent || now < this.holdUntil;
  }

  /** Something started playing: redraw for at least `holdMs` (the output latency) and while it sounds. */
  wake(holdMs = 400): void {
    this.silentShown = false;
    this.holdUntil = performance.now() + holdMs;
  }
}
