import type { DisplayData } from '../model/BehaviorData';
import type { SurfaceHit } from '../modes/Mode';

/**
 * The display surface's barycentric binding (format 1.4, docs/format.md): display vertex d
 * takes Σ_k w[3d + k] · value(ids[3d + k]), where ids are the finest-level corners of its
 * closest face — the arithmetic of physcan/geometry/display_fields.py, so both languages give
 * the same numbers (tests/golden/viewer_display.json). Every method writes into a caller's
 * array: nothing is allocated per call (the frame loop uses them).
 */
export class DisplayMap {
  /** D: display vertices. */
  readonly count: number;
  /** (D·3) finest-level vertex ids. */
  readonly ids: Uint32Array;
  /** (D·3) weights. */
  readonly w: Float32Array;

  constructor(display: DisplayData, finestFaces: Uint32Array, modelCount: number) {
    const D = display.vertexCount, F = finestFaces.length / 3;
    this.count = D;
    this.ids = new Uint32Array(3 * D);
    this.w = new Float32Array(3 * D);
    for (let d = 0; d < D; d++) {
      const f = display.face[d];
      if (f >= F) throw new Error(`display.face[${d}] = ${f}; allowed: < ${F} (the finest level's faces)`);
      for (let k = 0; k < 3; k++) {
        const id = finestFaces[3 * f + k];
        if (id >= modelCount) throw new Error(`display: face ${f} names vertex ${id}; allowed: < ${modelCount}`);
        this.ids[3 * d + k] = id;
        this.w[3 * d + k] = display.bary[3 * d + k];
      }
    }
  }

  /** out[d] = Σ_k w · src[ids] for a per-vertex scalar (V_L,) → (D,). */
  scalar(src: ArrayLike<number>, out: Float32Array | Float64Array): void {
    const { ids, w } = this;
    for (let d = 0, j = 0; d < this.count; d++, j += 3) {
      out[d] = w[j] * src[ids[j]] + w[j + 1] * src[ids[j + 1]] + w[j + 2] * src[ids[j + 2]];
    }
  }

  /** out[3d + c] = base[3d + c] + scale · Σ_k w · src[3 ids + c] for per-vertex triples (V_L·3) → (D·3);
   * `base` null: no base (colours). Returns max over d of |Σ_k w · src| (a displacement's magnitude). */
  triples(src: ArrayLike<number>, out: Float32Array | Float64Array, base: ArrayLike<number> | null = null, scale = 1): number {
    const { ids, w } = this;
    let max2 = 0;
    for (let d = 0, j = 0; d < this.count; d++, j += 3) {
      const a = 3 * ids[j], b = 3 * ids[j + 1], c = 3 * ids[j + 2], w0 = w[j], w1 = w[j + 1], w2 = w[j + 2];
      const x = w0 * src[a] + w1 * src[b] + w2 * src[c];
      const y = w0 * src[a + 1] + w1 * src[b + 1] + w2 * src[c + 1];
      const z = w0 * src[a + 2] + w1 * src[b + 2] + w2 * src[c + 2];
      const o = 3 * d;
      out[o] = (base ? base[o] : 0) + scale * x;
      out[o + 1] = (base ? base[o + 1] : 0) + scale * y;
      out[o + 2] = (base ? base[o + 2] : 0) + scale * z;
      const q = x * x + y * y + z * z;
      if (q > max2) max2 = q;
    }
    return Math.sqrt(max2);
  }

  /**
   * A hit on display triangle (a, b, c) at barycentric (ba, bb, bc) as a model hit: the
   * binding of the display corner nearest the hit (largest weight) — its finest face's
   * vertex ids and weights; the point (x, y, z) stays where the ray met the display surface.
   */
  hitToModel(a: number, b: number, c: number, ba: number, bb: number, bc: number, out: SurfaceHit): void {
    const d = ba >= bb && ba >= bc ? a : bb >= bc ? b : c;
    const j = 3 * d;
    out.i0 = this.ids[j]; out.i1 = this.ids[j + 1]; out.i2 = this.ids[j + 2];
    out.b0 = this.w[j]; out.b1 = this.w[j + 1]; out.b2 = this.w[j + 2];
  }
}
