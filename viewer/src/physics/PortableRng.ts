/**
 * A seeded generator that TypeScript and Python compute identically
 * (physcan/portable_rng.py is the twin): xoshiro128** (Blackman & Vigna 2018,
 * 32-bit words, so only `Math.imul`, shifts and xors), seeded by four rounds of
 * murmur3's fmix32 over a Weyl sequence, uniform doubles from 53 random bits, and
 * normal deviates by Box–Muller (one deviate per pair of uniforms, the sine is dropped).
 *
 * The integer stream is bit-identical across languages; normal deviates agree to the
 * libm's last ulp (V8 and glibc `log`/`cos` are both within 1 ulp).
 */
export class PortableRng {
  private s0 = 0;
  private s1 = 0;
  private s2 = 0;
  private s3 = 0;

  constructor(seed: number) {
    this.reseed(seed);
  }

  static fmix32(h: number): number {
    h ^= h >>> 16;
    h = Math.imul(h, 0x85ebca6b);
    h ^= h >>> 13;
    h = Math.imul(h, 0xc2b2ae35);
    h ^= h >>> 16;
    return h >>> 0;
  }

  /** Restart the stream from a seed (an integer; taken modulo 2³²). */
  reseed(seed: number): void {
    let z = Math.trunc(seed) >>> 0;
    z = (z + 0x9e3779b9) >>> 0; this.s0 = PortableRng.fmix32(z);
    z = (z + 0x9e3779b9) >>> 0; this.s1 = PortableRng.fmix32(z);
    z = (z + 0x9e3779b9) >>> 0; this.s2 = PortableRng.fmix32(z);
    z = (z + 0x9e3779b9) >>> 0; this.s3 = PortableRng.fmix32(z);
    if ((this.s0 | this.s1 | this.s2 | this.s3) === 0) this.s0 = 1;
  }

  /** Next 32-bit unsigned integer. */
  nextUint32(): number {
    const s1 = this.s1;
    const m = Math.imul(s1, 5);
    const result = Math.imul((m << 7) | (m >>> 25), 9) >>> 0;
    const t = s1 << 9;
    this.s2 ^= this.s0;
    this.s3 ^= this.s1;
    this.s1 ^= this.s2;
    this.s0 ^= this.s3;
    this.s2 ^= t;
    this.s3 = (this.s3 << 11) | (this.s3 >>> 21);
    return result;
  }

  /** Uniform double in [0, 1) from 53 bits: (a >> 5)·2²⁶ + (b >> 6), over 2⁵³. */
  uniform(): number {
    const a = this.nextUint32() >>> 5;
    const b = this.nextUint32() >>> 6;
    return (a * 67108864 + b) / 9007199254740992;
  }

  /** Standard normal deviate: √(−2 ln(1 − u₁)) cos(2π u₂). */
  normal(): number {
    const u1 = 1 - this.uniform();
    const u2 = this.uniform();
    return Math.sqrt(-2 * Math.log(u1)) * Math.cos(2 * Math.PI * u2);
  }
}
