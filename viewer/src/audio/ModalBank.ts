/**
 * A bank of complex one-pole resonators, the TypeScript twin of physcan/sound/synth.py
 * (paper §7, Eq. 3): z_n[k] = p_n z_n[k−1] + a_n x[k], y[k] = Σ_n Im z_n[k],
 * p_n = exp((−d_n + 2πi f_n)/fs). x is the contact force integrated over each sample
 * (N·s), a the contact's complex gains a·e^{iφ} (Pa/(N·s); φ = 0 for the paper's real-gain
 * model), y the pressure (Pa). Computed sample by sample in float64; all storage is
 * preallocated for `maxModes`. The real-time contract (physcan/realtime.py): `block`
 * overwrites `out` and never allocates or throws, `clear` returns to the silent bank with no
 * contact. Modes whose |z| falls below `gatePa` at a block end are zeroed (no subnormals).
 */
export class ModalBank {
  readonly maxModes: number;
  modeCount = 0;
  gatePa = 1e-12;
  private readonly pr: Float64Array;
  private readonly pi: Float64Array;
  private readonly zr: Float64Array;
  private readonly zi: Float64Array;
  private readonly gr: Float64Array;
  private readonly gi: Float64Array;

  constructor(maxModes: number) {
    this.maxModes = maxModes;
    // poles p, states z and gains a, real and imaginary parts, one slot per mode
    [this.pr, this.pi, this.zr, this.zi, this.gr, this.gi] = Array.from({ length: 6 }, () => new Float64Array(maxModes));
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
    }
    this.clear();
  }

  /**
   * Contact gains (N,) Pa/(N·s), applied to input from now on: real parts `re`, imaginary
   * parts `im` (null: real gains, the paper's Eq. 3). Parts below 1e-20 in magnitude are flushed.
   */
  setGains(re: ArrayLike<number>, im: ArrayLike<number> | null = null): void {
    const n = Math.min(this.modeCount, re.length);
    for (let i = 0; i < n; i++) {
      const r = re[i], q = im === null || i >= im.length ? 0 : im[i];
      const tiny = r * r + q * q < 1e-40;
      this.gr[i] = tiny ? 0 : r;
      this.gi[i] = tiny ? 0 : q;
    }
  }

  /** Back to the state setModes gave: silent, no contact (gains zero). */
  clear(): void {
    this.zr.fill(0);
    this.zi.fill(0);
    this.gr.fill(0);
    this.gi.fill(0);
  }

  /** Write `out[k] = scale · y[k]` (overwritten) for x = `excitation` (N·s per sample, or null for none). */
  block(excitation: Float64Array | null, out: Float32Array, scale: number): Float32Array {
    const B = out.length;
    const n = this.modeCount;
    const { pr, pi, zr, zi, gr, gi } = this;
    for (let k = 0; k < B; k++) {
      const x = excitation === null ? 0 : excitation[k];
      let y = 0;
      for (let i = 0; i < n; i++) {
        const r = pr[i] * zr[i] - pi[i] * zi[i] + gr[i] * x;
        const im = pr[i] * zi[i] + pi[i] * zr[i] + gi[i] * x;
        zr[i] = r;
        zi[i] = im;
        y += im;
      }
      out[k] = scale * y;
    }
    const g2 = this.gatePa * this.gatePa;
    for (let i = 0; i < n; i++) {
      if (zr[i] * zr[i] + zi[i] * zi[i] < g2) {
        zr[i] = 0;
        zi[i] = 0;
      }
    }
    return out;
  }
}
