import type { BehaviorData } from '../model/BehaviorData';
import { VertexGraph } from '../model/VertexGraph';
import { ColorMap } from './ColorMap';

export const OVERLAYS = ['surface', 'friction', 'stiffness', 'timbre', 'measured'] as const;
export type Overlay = (typeof OVERLAYS)[number];

/** What an overlay shows, with its range, for the legend. */
export interface OverlayInfo { available: boolean; label: string; lo: number; hi: number; unit: string }

/**
 * Per-display-vertex colours for the overlays (computed once per model): friction μ,
 * stiffness (1 / normal self-compliance n·U_jj·n / a_j, N/m), timbre (the gain vectors'
 * first three principal components of log|a| as RGB) and the measured vertices.
 * Data on a subset of vertices is carried to the rest by nearest vertex along edges.
 */
export class OverlayColors {
  readonly colors = new Map<Overlay, Float32Array>();
  readonly info = new Map<Overlay, OverlayInfo>();
  private readonly graph: VertexGraph;
  private readonly V: number;

  constructor(readonly model: BehaviorData, faces: Uint32Array, vertexCount: number, baseColors: Float32Array | null) {
    this.V = vertexCount;
    this.graph = new VertexGraph(faces, vertexCount);
    const surface = baseColors ?? new Float32Array(3 * vertexCount).fill(0.75);
    this.colors.set('surface', surface);
    this.info.set('surface', { available: true, label: 'surface colour', lo: 0, hi: 0, unit: '' });
    this.friction();
    this.stiffness();
    this.timbre();
    this.measured();
  }

  /**
   * Colour by a per-vertex value. `log`: map log10 of the value between its 2nd and 98th
   * percentiles (stiffness spans decades, and the vertices next to the fixture would
   * otherwise push every other vertex to one colour); values outside are clamped.
   */
  private scalar(name: Overlay, ids: ArrayLike<number>, values: Float64Array, label: string, unit: string,
    log = false): void {
    const t = log ? values.map((x) => (x > 0 ? Math.log10(x) : NaN)) : values;
    const finite = Array.from(t).filter((x) => Number.isFinite(x)).sort((a, b) => a - b);
    let lo = finite.length ? finite[0] : 0, hi = finite.length ? finite[finite.length - 1] : 1;
    if (log && finite.length > 10) {
      lo = finite[Math.floor(0.02 * (finite.length - 1))];
      hi = finite[Math.ceil(0.98 * (finite.length - 1))];
    }
    const near = this.graph.nearestSource(Uint32Array.from(ids));
    const out = new Float32Array(3 * this.V);
    const span = hi > lo ? hi - lo : 1;
    for (let v = 0; v < this.V; v++) {
      const x = near[v] < 0 ? NaN : t[near[v]];
      if (!Number.isFinite(x)) { out.fill(0.4, 3 * v, 3 * v + 3); continue; }
      ColorMap.write(Math.min(Math.max((x - lo) / span, 0), 1), out, 3 * v);
    }
    this.colors.set(name, out);
    this.info.set(name, { available: true, label: log ? `${label}, log scale` : label,
      lo: log ? 10 ** lo : lo, hi: log ? 10 ** hi : hi, unit });
  }

  private unavailable(name: Overlay, label: string): void {
    this.info.set(name, { available: false, label, lo: 0, hi: 0, unit: '' });
  }

  private friction(): void {
    const c = this.model.contactTexture;
    if (!c || c.vertexIds.length === 0) return this.unavailable('friction', 'friction μ');
    this.scalar('friction', c.vertexIds, Float64Array.from(c.mu), 'friction μ', '');
  }

  private stiffness(): void {
    const d = this.model.deformation, mesh = this.model.mesh;
    if (!d || !mesh || d.freeCount === 0) return this.unavailable('stiffness', 'stiffness');
    const lv = mesh.levels[d.level];
    const normals = VertexGraph.normals(mesh.vertices, lv.faces, lv.vertexCount);
    const n = d.freeCount, N3 = 3 * n;
    const k = new Float64Array(n);
    for (let j = 0; j < n; j++) {
      const v = d.freeIds[j], b = 3 * j;
      let s = 0;
      for (let a = 0; a < 3; a++) {
        for (let c = 0; c < 3; c++) s += normals[3 * v + a] * d.U[(b + a) * N3 + b + c] * normals[3 * v + c];
      }
      const compliance = s / d.vertexAreas[j];
      k[j] = compliance > 0 ? 1 / compliance : NaN;
    }
    this.scalar('stiffness', d.freeIds, k, 'stiffness (1/self-compliance)', 'N/m', true);
  }

  private timbre(): void {
    const s = this.model.sound;
    if (!s || s.vertexCount === 0 || s.modeCount === 0) return this.unavailable('timbre', 'timbre');
    const N = s.modeCount, K = s.vertexCount;
    // rows: vertices, columns: log|a| per mode, centred
    const X = new Float64Array(K * N);
    const mean = new Float64Array(N);
    for (let k = 0; k < K; k++) {
      for (let n = 0; n < N; n++) {
        const x = Math.log(Math.abs(s.gains[n * K + k]) + 1e-12);
        X[k * N + n] = x;
        mean[n] += x / K;
      }
    }
    for (let k = 0; k < K; k++) for (let n = 0; n < N; n++) X[k * N + n] -= mean[n];
    const proj = new Float64Array(K * 3);
    const vec = new Float64Array(N), tmp = new Float64Array(K);
    for (let c = 0; c < 3; c++) {
      for (let n = 0; n < N; n++) vec[n] = Math.cos(1 + n * (c + 1));
      for (let it = 0; it < 60; it++) {   // power iteration on XᵀX
        for (let k = 0; k < K; k++) { let t = 0; for (let n = 0; n < N; n++) t += X[k * N + n] * vec[n]; tmp[k] = t; }
        let norm = 0;
        for (let n = 0; n < N; n++) { let t = 0; for (let k = 0; k < K; k++) t += X[k * N + n] * tmp[k]; vec[n] = t; norm += t * t; }
        norm = Math.sqrt(norm) || 1;
        for (let n = 0; n < N; n++) vec[n] /= norm;
      }
      for (let k = 0; k < K; k++) {
        let t = 0; for (let n = 0; n < N; n++) t += X[k * N + n] * vec[n];
        proj[3 * k + c] = t;
        for (let n = 0; n < N; n++) X[k * N + n] -= t * vec[n];   // deflate
      }
    }
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let k = 0; k < K; k++) for (let c = 0; c < 3; c++) {
      lo[c] = Math.min(lo[c], proj[3 * k + c]); hi[c] = Math.max(hi[c], proj[3 * k + c]);
    }
    const near = this.graph.nearestSource(s.vertexIds);
    const out = new Float32Array(3 * this.V).fill(0.4);
    for (let v = 0; v < this.V; v++) {
      const k = near[v];
      if (k < 0) continue;
      for (let c = 0; c < 3; c++) out[3 * v + c] = 0.15 + 0.85 * (hi[c] > lo[c] ? (proj[3 * k + c] - lo[c]) / (hi[c] - lo[c]) : 0.5);
    }
    this.colors.set('timbre', out);
    this.info.set('timbre', { available: true, label: 'timbre (gain PCA → RGB)', lo: 0, hi: 0, unit: '' });
  }

  private measured(): void {
    const out = new Float32Array(3 * this.V).fill(0.55);
    let any = false;
    const mark = (v: number, r: number, g: number, b: number) => {
      if (v >= this.V) return;
      out[3 * v] = r; out[3 * v + 1] = g; out[3 * v + 2] = b; any = true;
    };
    const d = this.model.deformation;
    if (d) for (let j = 0; j < d.freeCount; j++) if (d.measured[j] === 2) mark(d.freeIds[j], 0.9, 0.25, 0.2);
    const c = this.model.contactTexture;
    if (c) for (let j = 0; j < c.vertexIds.length; j++) if (c.measured[j] === 1) mark(c.vertexIds[j], 0.2, 0.5, 0.95);
    const s = this.model.sound;
    if (s) for (let j = 0; j < s.vertexCount; j++) mark(s.vertexIds[j], 0.98, 0.8, 0.1);
    if (!any) return this.unavailable('measured', 'measured vertices');
    this.colors.set('measured', out);
    this.info.set('measured', { available: true, label: 'measured: probed (red), rubbed (blue), pinged (yellow)', lo: 0, hi: 0, unit: '' });
  }
}
