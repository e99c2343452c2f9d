/** Live spectrum of what is playing (AnalyserNode magnitudes in dB, drawn on a canvas). */
export class Spectrum {
  private data: Float32Array<ArrayBuffer> = new Float32Array(1024);
  private readonly g: CanvasRenderingContext2D | null;

  constructor(private readonly canvas: HTMLCanvasElement) {
    this.g = canvas.getContext('2d');
  }

  draw(analyser: AnalyserNode | null): void {
    const g = this.g;
    if (!g || !analyser) return;
    if (this.data.length !== analyser.frequencyBinCount) this.data = new Float32Array(analyser.frequencyBinCount);
    analyser.getFloatFrequencyData(this.data);
    const w = this.canvas.width, h = this.canvas.height, n = this.data.length;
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
  }
}
