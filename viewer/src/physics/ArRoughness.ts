import type { NoiseSource } from './NoiseSource';

/** AR values generated at the first contact, so the process starts near stationarity (physcan/realtime.py). */
export const BURN_IN = 64;
/** A jump longer than this many spatial steps Δ restarts the sequence from there. */
export const MAX_VALUES_PER_STEP = 4096;
const NOISE_BLOCK = 4096;

/**
 * The one AR roughness process of the contact texture (paper §6 "Rendering"), the port of
 * physcan/realtime.py `ArRoughness`: x(j) = Σ_i a_i x(j−i) + σ ε_j on the spatial step Δ, one
 * value per Δ travelled, ε the normals of `source` (PortableRng(seed): the stream Python
 * draws). `position` is in units of Δ; the value there is the linear interpolation of the two
 * newest values. Shared by the μ_e renderer (TextureRenderer) and the scraping excitation
 * (ScrapeExciter). Preallocated: `advance` never allocates or throws; `clear` returns to the
 * fresh process (the seed's first draw next).
 */
export class ArRoughness {
  private readonly ring: Float64Array;
  private readonly noise = new Float64Array(NOISE_BLOCK);
  private noiseI = 0;
  private head = 0;
  private newest = 0;
  position = 0;
  started = false;

  /** @param maxOrder the largest AR order it will run (ring length max(maxOrder, 2), as Python's). */
  constructor(maxOrder: number, private readonly source: NoiseSource) {
    this.ring = new Float64Array(Math.max(maxOrder, 2));
    source.fill(this.noise);
  }

  clear(): void {
    this.ring.fill(0);
    this.source.reset();
    this.source.fill(this.noise);
    this.noiseI = 0;
    this.head = 0;
    this.newest = 0;
    this.position = 0;
    this.started = false;
  }

  private generate(a: Float64Array, order: number, sigma: number, count: number): void {
    const ring = this.ring, R = ring.length;
    for (let c = 0; c < count; c++) {
      if (this.noiseI >= NOISE_BLOCK) {
        this.source.fill(this.noise);
        this.noiseI = 0;
      }
      let v = sigma * this.noise[this.noiseI++];
      const h = this.head;
      for (let i = 0; i < order; i++) v += a[i] * ring[(((h - i) % R) + R) % R];
      this.head = (h + 1) % R;
      ring[this.head] = v;
    }
    this.newest += count;
  }

  /** Move `steps` Δ (≥ 0) with AR coefficients `a` (order,) and innovation std σ; return μ̃ there. */
  advance(a: Float64Array, order: number, sigma: number, steps: number): number {
    if (!this.started) {
      this.generate(a, order, sigma, BURN_IN);
      this.newest = 1;
      this.started = true;
    }
    this.position += steps;
    const fl = Math.floor(this.position);
    let need = fl + 1 - this.newest;
    if (need > MAX_VALUES_PER_STEP) {
      this.newest += need - MAX_VALUES_PER_STEP;
      need = MAX_VALUES_PER_STEP;
    }
    if (need > 0) this.generate(a, order, sigma, need);
    const frac = this.position - fl;
    const R = this.ring.length;
    return (1.0 - frac) * this.ring[(((this.head - 1) % R) + R) % R] + frac * this.ring[this.head];
  }
}
