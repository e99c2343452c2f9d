import { ArRoughness } from '../physics/ArRoughness';
import { RngNoise } from '../physics/NoiseSource';

/**
 * Scraping excitation at audio rate (paper §7; DESIGN.md "Rendering"): the port of
 * physcan/contact_texture/render.py `scrape_block`. The contact texture's one roughness
 * process (ArRoughness, shared with the μ_e renderer) runs on the spatial step Δ and is
 * advanced by the distance travelled, speed/fs per sample, so its spectrum slides up with the
 * probe speed (pitch follows speed); μ_e = μ + μ̃ at the exact position, and the force
 * fluctuation into the modal bank is |f_n|(max(μ_e, 0) − μ) (N), x[k] = that / fs (N·s). The
 * AR coefficients, μ and σ of the current contact come from the main thread
 * (TextureRenderer.contact, the same barycentric mix in the reflection domain); innovations
 * are PortableRng(seed)'s normals, the stream Python's renderer draws for that seed. At most
 * `maxStepsPerSample` AR steps per sample (faster than Δ·fs·that is clamped: the real-time
 * bound; Python has none). The real-time contract: `block` overwrites its output and never
 * allocates or throws; `clear` returns to the fresh process.
 */
export class ScrapeExciter {
  static readonly MAX_ORDER = 32;
  /** Probe speed (m/s) when no per-sample speeds are given; normal force |f_n| (N); 0 = no contact. */
  speed = 0;
  force = 0;
  mu = 0;
  sigma = 0;
  order = 0;
  step = 1e-4;
  maxStepsPerSample = 8;
  /** μ_e (≥ 0) of the last sample written (NaN before the first, or after a contact ended):
   * the value the viewer's friction readout shows, so the readout and the sound share this one process. */
  muE = NaN;
  private readonly a = new Float64Array(ScrapeExciter.MAX_ORDER);
  private readonly ar: ArRoughness;

  constructor(seed: number) {
    this.ar = new ArRoughness(ScrapeExciter.MAX_ORDER, new RngNoise(seed));
  }

  /** The contact's AR coefficients a (p,) (x(k) = Σ a_i x(k−i) + σε), μ, σ and Δ (m); keeps the AR history. */
  setTexture(a: ArrayLike<number>, order: number, mu: number, sigma: number, step: number): void {
    this.order = Math.min(Math.max(order, 0), ScrapeExciter.MAX_ORDER);
    for (let i = 0; i < this.order; i++) this.a[i] = a[i];
    this.mu = mu;
    this.sigma = sigma;
    this.step = step > 0 ? step : 1e-4;
  }

  /** Back to the fresh state: no contact, the seed's first draw next. */
  clear(): void {
    this.ar.clear();
    this.speed = 0;
    this.force = 0;
    this.muE = NaN;
  }

  /**
   * Write `count` excitation samples (N·s) for rate fs into `out` (overwritten); per-sample
   * speeds (m/s) from `speeds[offset + k]` when given, else `speed`. Returns false (and zeros)
   * when there is no contact (force ≤ 0).
   */
  block(out: Float64Array, count: number, fs: number, speeds: Float64Array | null = null, offset = 0): boolean {
    if (!(this.force > 0)) {
      for (let k = 0; k < count; k++) out[k] = 0;
      return false;
    }
    const mu = this.mu, f = this.force, maxInc = this.maxStepsPerSample, ar = this.ar;
    for (let k = 0; k < count; k++) {
      const sp = speeds ? speeds[offset + k] : this.speed;
      let inc = (sp >= 0 ? sp : 0) / fs / this.step;
      if (inc > maxInc) inc = maxInc;
      const muE = mu + ar.advance(this.a, this.order, this.sigma, inc);
      const c = muE > 0 ? muE : 0;
      out[k] = (f * (c - mu)) / fs;
      this.muE = c;
    }
    return true;
  }
}
