import type { SoundData } from '../model/BehaviorData';
import type { GainField } from '../model/GainField';

/**
 * The complex contact gains a·e^{iφ} (Pa/(N·s)) anywhere on the display mesh, as
 * physcan/sound/synth.py `contact_gains` forms them: each sampled vertex's residues
 * a_nk e^{iφ_nk}, interpolated barycentrically over the triangle under the contact (paper §7);
 * a display vertex uses the gain column GainField chose for it (its own, or the nearest
 * sampled vertex's). A model without phases (format 1.0, or a fit with gains="real"), or
 * `usePhases = false`, gives the paper's real gains (Eq. 3): `im` is then null. `at` writes
 * into preallocated arrays.
 */
export class ContactGains {
  /** Real and imaginary parts of the last `at` (N,); `im` null for real gains. */
  readonly re: Float32Array;
  readonly im: Float32Array | null;
  /** (N, K) a cos φ and a sin φ (row-major), or the real gains and null. */
  private readonly tabRe: Float32Array;
  private readonly tabIm: Float32Array | null;

  constructor(readonly sound: SoundData, private readonly field: GainField, usePhases = true) {
    const { gains, phases, modeCount: N } = sound;
    this.re = new Float32Array(N);
    if (usePhases && phases && phases.length === gains.length) {
      this.tabRe = new Float32Array(gains.length);
      this.tabIm = new Float32Array(gains.length);
      for (let i = 0; i < gains.length; i++) {
        this.tabRe[i] = gains[i] * Math.cos(phases[i]);
        this.tabIm[i] = gains[i] * Math.sin(phases[i]);
      }
      this.im = new Float32Array(N);
    } else {
      this.tabRe = gains;
      this.tabIm = null;
      this.im = null;
    }
  }

  /** Gains at barycentric `b` over display vertices (i0, i1, i2) into `re` and `im`. */
  at(i0: number, i1: number, i2: number, b0: number, b1: number, b2: number): this {
    const { modeCount: N, vertexCount: K } = this.sound, col = this.field.column;
    const c0 = col[i0], c1 = col[i1], c2 = col[i2];
    // weight 0 for a vertex without a reachable column (−1), as GainField.at
    const w0 = c0 >= 0 ? b0 : 0, w1 = c1 >= 0 ? b1 : 0, w2 = c2 >= 0 ? b2 : 0;
    const k0 = Math.max(c0, 0), k1 = Math.max(c1, 0), k2 = Math.max(c2, 0);
    for (let pass = 0; pass < 2; pass++) {
      const tab = pass === 0 ? this.tabRe : this.tabIm, out = pass === 0 ? this.re : this.im;
      if (!tab || !out) break;
      for (let n = 0; n < N; n++) out[n] = w0 * tab[n * K + k0] + w1 * tab[n * K + k1] + w2 * tab[n * K + k2];
    }
    return this;
  }
}
