import { PortableRng } from '../physics/PortableRng';

const BURN_IN = 64;

/**
 * Scraping excitation at audio rate (paper §7; DESIGN.md "Rendering"): a line-by-line port of
 * physcan/contact_texture/render.py `scrape_excitation`. The contact texture's AR roughness
 * μ̃ runs on the spatial step Δ and is advanced by the distance travelled, speed/fs per
 * sample, so its spectrum slides up with the probe speed (pitch follows speed); μ_e = μ + μ̃
 * is interpolated linearly between the two newest AR values at the exact position, and the
 * force fluctuation into the modal bank is |f_n|(max(μ_e, 0) − μ) (N), x[k] = that / fs
 * (N·s). The AR coefficients, μ and σ of the current contact come from the main thread
 * (TextureRenderer.contact, the same barycentric mix in the reflection domain); the first
 * contact generates BURN_IN values, as Python does; innovations are PortableRng(seed)'s
 * normals, the stream Python's renderer draws for that seed. At most `maxStepsPerSample`
 * AR steps per sample (faster than Δ·fs·that is clamped: the real-time bound; Python has
 * none). Preallocated; `fill` never allocates or throws.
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
  /** Past μ̃ values (any length ≥ max(P, 2) gives the same values as Python's max(P, 2) ring). */
  private readonly ring = new Float64Array(ScrapeExciter.MAX_ORDER);
  private head = 0;
  private nGen = 0;
  private pos = 0;
  private started = false;
  private readonly rng: PortableRng;

  constructor(seed: number) {
    this.rng = new PortableRng(seed);
  }

  /** The contact's AR coefficients a (p,) (x(k) = Σ a_i x(k−i) + σε), μ, σ and Δ (m); keeps the AR history. */
  setTexture(a: ArrayLike<number>, order: number, mu: number, sigma: number, step: number): void {
    this.order = Math.min(Math.max(order, 0), ScrapeExciter.MAX_ORDER);
    for (let i = 0; i < this.order; i++) this.a[i] = a[i];
    this.mu = mu;
    this.sigma = sigma;
    this.step = step > 0 ? step : 1e-4;
  }

  private generate(count: number): void {
    const ring = this.ring, a = this.a, R = ring.length, P = this.order;
    for (let c = 0; c < count; c++) {
      let v = this.sigma * this.rng.normal();
      const h = this.head;
      for (let i = 0; i < P; i++) v += a[i] * ring[(((h - i) % R) + R) % R];
      this.head = (h + 1) % R;
      ring[this.head] = v;
    }
    this.nGen += count;
  }

  /**
   * Write `count` excitation samples (N·s) for rate fs into `out`; per-sample speeds (m/s)
   * from `speeds[offset + k]` when given, else `speed`. Returns false (and zeros) when there
   * is no contact (force ≤ 0).
   */
  fill(out: Float64Array, count: number, fs: number, speeds: Float64Array | null = null, offset = 0): boolean {
    if (!(this.force > 0)) {
      for (let k = 0; k < count; k++) out[k] = 0;
      return false;
    }
    if (!this.started) {
      this.generate(BURN_IN);
      this.nGen = 1;
      this.started = true;
    }
    const ring = this.ring, R = ring.length, mu = this.mu, f = this.force, maxInc = this.maxStepsPerSample;
    for (let k = 0; k < count; k++) {
      const sp = speeds ? speeds[offset + k] : this.speed;
      let inc = (sp >= 0 ? sp : 0) / fs / this.step;
      if (inc > maxInc) inc = maxInc;
      this.pos += inc;
      const fl = Math.floor(this.pos);
      const need = fl + 1 - this.nGen;
      if (need > 0) this.generate(need);
      const frac = this.pos - fl;
      const muE = mu + (1.0 - frac) * ring[(((this.head - 1) % R) + R) % R] + frac * ring[this.head];
      const c = muE > 0 ? muE : 0;
      out[k] = (f * (c - mu)) / fs;
      this.muE = c;
    }
    return true;
  }
}
