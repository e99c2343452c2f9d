/**
 * A bank of complex one-pole resonators, the TypeScript twin of physcan/sound/synth.py
 * (paper §7, Eq. 3): z_n[k] = p_n z_n[k−1] + a_n x[k], y[k] = Σ_n Im z_n[k],
 * p_n = exp((−d_n + 2πi f_n)/fs). x is the contact force integrated over each sample
 * (N·s), a the contact's gains (Pa/(N·s)), y the pressure (Pa). Computed sample by sample
 * in float64; all storage is preallocated for `maxModes`, so `process` never allocates.
 * Modes whose |z| falls below `gatePa` at a block end are zeroed (no subnormals).
 */
export class ModalBank {
  readonly maxModes: number;
  modeCount = 0;
  gatePa = 1e-12;
  private readonly pr: Float64Array;
  private readonly pi: Float64Array;
  private readonly zr: Float64Array;
  private readonly zi: Float64Array;
  private readonly gain: Float64Array;

  constructor(maxModes: number) {
    this.maxModes = maxModes;
    this.pr = new Float64Array(maxModes);
    this.pi = new Float64Array(maxModes);
    this.zr = new Float64Array(maxModes);
    this.zi = new Float64Array(maxModes);
    this.gain = new Float64Array(maxModes);
  }

  /** Load modes (Hz, 1/s) for sample rate fs (Hz); silences the bank. Extra modes are dropped. */
  setModes(frequencies: ArrayLike<number>, decayRates: ArrayLike<number>, fs: number): void {
    const n = Math.min(frequencies.length, this.maxModes);
    this.modeCount = n;
    for (let i = 0; i < n; i++) {
      const r = Math.exp(-decayRates[i] / fs);
      const th = (2 * Math.PI * frequencies[i]) / fs;
      this.pr[i] = r * Math.cos(th);
      this.pi[i] = r * Math.sin(th);
      this.zr[i] = 0;
      this.zi[i] = 0;
      this.gain[i] = 0;
    }
  }

  /** Contact gains (N,) Pa/(N·s), applied to input from now on. */
  setGains(gains: ArrayLike<number>): void {
    const n = Math.min(this.modeCount, gains.length);
    for (let i = 0; i < n; i++) this.gain[i] = Math.abs(gains[i]) < 1e-20 ? 0 : gains[i];
  }

  clear(): void {
    this.zr.fill(0);
    this.zi.fill(0);
  }

  /** Add `out[k] += scale · y[k]` for x = `excitation` (N·s per sample, or null for none). */
  process(excitation: Float64Array | null, out: Float32Array, scale: number): void {
    const B = out.length;
    const n = this.modeCount;
    const { pr, pi, zr, zi, gain } = this;
    for (let k = 0; k < B; k++) {
      const x = excitation === null ? 0 : excitation[k];
      let y = 0;
      for (let i = 0; i < n; i++) {
        const r = pr[i] * zr[i] - pi[i] * zi[i] + gain[i] * x;
        const im = pr[i] * zi[i] + pi[i] * zr[i];
        zr[i] = r;
        zi[i] = im;
        y += im;
      }
      out[k] += scale * y;
    }
    const g2 = this.gatePa * this.gatePa;
    for (let i = 0; i < n; i++) {
      if (zr[i] * zr[i] + zi[i] * zi[i] < g2) {
        zr[i] = 0;
        zi[i] = 0;
      }
    }
  }
}
