/**
 * The raised-cosine contact-force pulse of physcan/sound/pulse.py (`pulse_samples`), sampled
 * as the pulse's exact area around each sample, [(n−½)/fs, (n+½)/fs) ∩ [0, τ] (N·s per
 * sample, summing to J; the midpoint rule):
 * f(u) = (J/τ)(1 − cos(2πu/τ)) on [0, τ]. τ = 0 gives one sample of J (an ideal impulse).
 * Loudness follows the impact speed: J = (1 + e)·m·v for a striker of mass m (kg)
 * hitting at v (m/s) with restitution e.
 */
export class ImpactPulse {
  /** Preallocated samples; `length` of them are valid. */
  readonly samples: Float64Array;
  length = 0;

  constructor(maxSamples = 4096) {
    this.samples = new Float64Array(maxSamples);
  }

  /** Impulse J (N·s) of a striker: mass kg, speed m/s, restitution in [0, 1]. */
  static impulseOf(massKg: number, speed: number, restitution: number): number {
    return (1 + restitution) * massKg * speed;
  }

  /** Fill `samples` for pulse width τ (s, 0 = impulse), area J (N·s), rate fs (Hz). */
  set(widthS: number, impulseNs: number, fs: number): this {
    const out = this.samples;
    if (!(widthS > 0)) {
      out[0] = impulseNs;
      this.length = 1;
      return this;
    }
    const n = Math.min(Math.ceil(widthS * fs) + 2, out.length);
    const om = (2 * Math.PI) / widthS;
    let prev = 0;   // edge 0 is clipped to 0, where the cumulative area is 0
    for (let i = 1; i <= n; i++) {
      const e = Math.min(Math.max((i - 0.5) / fs, 0), widthS);
      const cum = (impulseNs / widthS) * (e - Math.sin(om * e) / om);
      out[i - 1] = cum - prev;
      prev = cum;
    }
    this.length = n;
    return this;
  }
}
