import type { ContactTextureData } from '../model/BehaviorData';
import { ArRoughness } from './ArRoughness';
import type { NoiseSource } from './NoiseSource';

/**
 * μ_e at a moving contact point (paper §6 "Rendering"): the port of
 * physcan/contact_texture/render.py (`init_texture` / `texture_block` / `clear_texture`), so
 * that for the same noise stream the two give the same μ_e sequence to float64 rounding. The
 * three vertex models of the contact triangle are mixed barycentrically in the reflection
 * domain (always stable), turned into AR coefficients by the step-up recursion, and the one
 * roughness process (ArRoughness) runs on the spatial step Δ, advanced by distance;
 * μ_e = μ + μ̃ (≥ 0). The real-time contract (physcan/realtime.py): `block` overwrites its
 * output, `stepTexture` is one sample, `clear` returns to the fresh state; nothing on those
 * paths allocates or throws.
 */
export class TextureRenderer {
  readonly P: number;
  readonly step: number;
  /** AR coefficients (P,) of the current contact (a_i, x(k) = Σ a_i x(k−i) + σε). */
  readonly a: Float64Array;
  /** Interpolated μ and σ of the current contact. */
  mu = 0;
  sigma = 0;
  private readonly k: Float64Array;
  private readonly tmp: Float64Array;
  private readonly row: Int32Array<ArrayBufferLike>;
  private readonly ar: ArRoughness;
  /** True once `stepTexture` ran (the live rub's test: with sound playing, only the worklet's process runs). */
  startedAny = false;

  /**
   * @param rows (V,) texture row each mesh vertex uses (−1: none reachable, row 0) — the
   *   nearest textured vertex along mesh edges (`VertexGraph.nearestSource(tex.vertexIds)`),
   *   the rule of physcan/sound/render.py `render_scrape_wav` (physcan.meshops.nearest_source,
   *   identical traversal). Without it a vertex not in the texture uses row 0, as
   *   `physcan.contact_texture.render.step_texture` does for an unknown id.
   */
  constructor(private readonly tex: ContactTextureData, source: NoiseSource, rows?: Int32Array<ArrayBufferLike>) {
    this.P = tex.maxOrder;
    this.step = tex.step;
    this.a = new Float64Array(this.P);
    this.k = new Float64Array(this.P);
    this.tmp = new Float64Array(this.P);
    if (rows) this.row = rows;
    else {
      let maxId = 0;
      for (let i = 0; i < tex.vertexIds.length; i++) maxId = Math.max(maxId, tex.vertexIds[i]);
      this.row = new Int32Array(maxId + 1).fill(-1);
      for (let i = 0; i < tex.vertexIds.length; i++) this.row[tex.vertexIds[i]] = i;
    }
    this.ar = new ArRoughness(this.P, source);
  }

  private rowOf(vid: number): number {
    const r = vid >= 0 && vid < this.row.length ? this.row[vid] : -1;
    return r < 0 ? 0 : r;
  }

  /** Mix the contact triangle's models into `a`, `mu`, `sigma`. */
  contact(v0: number, v1: number, v2: number, b0: number, b1: number, b2: number): void {
    let w0 = b0, w1 = b1, w2 = b2;
    if (!(w0 >= 0 && w1 >= 0 && w2 >= 0) || !(w0 + w1 + w2 > 0)) {
      w0 = w0 > 0 ? w0 : 0; w1 = w1 > 0 ? w1 : 0; w2 = w2 > 0 ? w2 : 0;
      if (!(w0 + w1 + w2 > 0)) { w0 = 1; w1 = 1; w2 = 1; }
    }
    const tot = w0 + w1 + w2;
    const r0 = this.rowOf(v0), r1 = this.rowOf(v1), r2 = this.rowOf(v2);
    const { k, a, tmp, P } = this;
    const R = this.tex.reflection;
    for (let i = 0; i < P; i++) k[i] = (w0 * R[r0 * P + i] + w1 * R[r1 * P + i] + w2 * R[r2 * P + i]) / tot;
    for (let m = 0; m < P; m++) {
      const km = k[m];
      for (let i = 0; i < m; i++) tmp[i] = a[i] + km * a[m - 1 - i];
      for (let i = 0; i < m; i++) a[i] = tmp[i];
      a[m] = km;
    }
    for (let i = 0; i < P; i++) a[i] = -a[i];
    const mu = this.tex.mu, sg = this.tex.sigma;
    this.mu = (w0 * mu[r0] + w1 * mu[r1] + w2 * mu[r2]) / tot;
    this.sigma = (w0 * sg[r0] + w1 * sg[r1] + w2 * sg[r2]) / tot;
  }

  /** Advance `distance` m at the contact (face vertex ids, barycentric weights); return μ_e. */
  stepTexture(v0: number, v1: number, v2: number, b0: number, b1: number, b2: number, distance: number): number {
    this.contact(v0, v1, v2, b0, b1, b2);
    this.startedAny = true;
    const d = distance >= 0 ? distance : 0;
    const muE = this.mu + this.ar.advance(this.a, this.P, this.sigma, d / this.step);
    return muE > 0 ? muE : 0;
  }

  /**
   * μ_e for `out.length` contact samples into `out` (overwritten; returned): face vertex ids
   * `faces` (3B,), barycentric weights `bary` (3B,), distances (B,) m travelled before each.
   */
  block(faces: ArrayLike<number>, bary: ArrayLike<number>, distances: ArrayLike<number>, out: Float64Array): Float64Array {
    for (let t = 0; t < out.length; t++) {
      out[t] = this.stepTexture(faces[3 * t], faces[3 * t + 1], faces[3 * t + 2],
        bary[3 * t], bary[3 * t + 1], bary[3 * t + 2], distances[t]);
    }
    return out;
  }

  /** Back to the fresh state: no contact yet, the seed's first draw next. */
  clear(): void {
    this.ar.clear();
  }
}
