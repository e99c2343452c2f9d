import { PortableRng } from './PortableRng';

/** Fills a buffer with standard normal deviates (the texture renderer's innovations). */
export interface NoiseSource {
  fill(out: Float64Array): void;
}

/** Normal deviates from the portable seeded generator (see PortableRng). */
export class RngNoise implements NoiseSource {
  private readonly rng: PortableRng;
  constructor(seed: number) { this.rng = new PortableRng(seed); }
  fill(out: Float64Array): void { for (let i = 0; i < out.length; i++) out[i] = this.rng.normal(); }
}

/**
 * A recorded stream of deviates, replayed in order (wrapping at the end). The browser
 * tests feed numpy's `default_rng(seed).standard_normal` stream through it, so the
 * TypeScript renderer reproduces physcan.contact_texture.render for the same seed.
 */
export class RecordedNoise implements NoiseSource {
  private i = 0;
  constructor(private readonly values: Float64Array) {}
  fill(out: Float64Array): void {
    const v = this.values;
    for (let k = 0; k < out.length; k++) {
      out[k] = v[this.i];
      this.i = (this.i + 1) % v.length;
    }
  }
}
