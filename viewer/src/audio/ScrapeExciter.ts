import { PortableRng } from '../physics/PortableRng';

/**
 * Scraping excitation at audio rate (DESIGN.md "Rendering"): the contact texture's AR
 * roughness μ̃ is advanced by distance — one AR step per Δ travelled — so its spectrum
 * slides up with the probe speed (pitch follows speed); the force into the modal bank is
 * F_n·μ̃ per sample, x[k] = F_n μ̃(s_k) / fs (N·s), μ̃ linearly interpolated in distance.
 * AR in direct form μ̃(k) = Σ a_i μ̃(k−i) + σε(k); at most `maxStepsPerSample` steps per
 * sample (a speed beyond Δ·fs·that is clamped). Preallocated; `fill` never allocates.
 */
export class ScrapeExciter {
  static readonly MAX_ORDER = 32;
  speed = 0;
  force = 0;
  step = 1e-4;
  sigma = 0;
  order = 0;
  maxStepsPerSample = 8;
  private readonly a = new Float64Array(ScrapeExciter.MAX_ORDER);
  private readonly hist = new Float64Array(ScrapeExciter.MAX_ORDER);
  private prev = 0;
  private cur = 0;
  private frac = 0;
  private readonly rng: PortableRng;

  constructor(seed: number) {
    this.rng = new PortableRng(seed);
  }

  /** Set AR coefficients a (p,), σ, Δ (m); keeps the AR history. */
  setTexture(a: ArrayLike<number>, order: number, sigma: number, step: number): void {
    this.order = Math.min(order, ScrapeExciter.MAX_ORDER);
    for (let i = 0; i < this.order; i++) this.a[i] = a[i];
    this.sigma = sigma;
    this.step = step > 0 ? step : 1e-4;
  }

  private advance(): void {
    const p = this.order;
    const h = this.hist;
    let v = this.sigma * this.rng.normal();
    for (let i = 0; i < p; i++) v += this.a[i] * h[i];
    for (let i = p - 1; i > 0; i--) h[i] = h[i - 1];
    if (p > 0) h[0] = v;
    this.prev = this.cur;
    this.cur = v;
  }

  /** Write `count` excitation samples (N·s) for rate fs into `out`; returns true if any is non-zero. */
  fill(out: Float64Array, count: number, fs: number): boolean {
    if (!(this.speed > 0) || !(this.force > 0)) {
      for (let k = 0; k < count; k++) out[k] = 0;
      return false;
    }
    const ds = Math.min(this.speed / fs / this.step, this.maxStepsPerSample);
    const scale = this.force / fs;
    for (let k = 0; k < count; k++) {
      this.frac += ds;
      while (this.frac >= 1) {
        this.frac -= 1;
        this.advance();
      }
      out[k] = scale * (this.prev + (this.cur - this.prev) * this.frac);
    }
    return true;
  }
}
