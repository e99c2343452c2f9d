import { PortableRng } from './PortableRng';

/** Fills a buffer with standard normal deviates (the roughness process's innovations). */
export interface NoiseSource {
  fill(out: Float64Array): void;
  /** Back to the first deviate (the real-time contract's `clear`). */
  reset(): void;
}

/** Normal deviates from the portable seeded generator (see PortableRng). */
export class RngNoise implements NoiseSource {
  private readonly rng: PortableRng;
  constructor(private readonly seed: number) { this.rng = new PortableRng(seed); }
  fill(out: Float64Array): void { for (let i = 0; i < out.length; i++) out[i] = this.rng.normal(); }
  reset(): void { this.rng.reseed(this.seed); }
}
