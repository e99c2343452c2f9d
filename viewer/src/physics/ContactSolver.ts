import { VertexGraph } from '../model/VertexGraph';
import type { DeformationData, MeshData } from '../model/BehaviorData';

/**
 * Capacitance-matrix contact over the Green's function (paper §5; James & Pai 1999): a
 * line-by-line port of physcan/deformation/contact.py (`init_contact` / `contact_block` /
 * `clear_contact`).
 * A spherical probe (the pressure mask) presses the free surface; contact vertices S get
 * frictionless normal constraints n_iᵀu_i = t_i; the capacitance system C λ = t,
 * C_ij = n_iᵀ U_ij n_j, is kept as C⁻¹ grown by a bordered update and shrunk by the matching
 * downdate as S changes one vertex at a time; u = U_:S (nλ)_S, force on the probe
 * −Σ A_i λ_i n_i (N). Columns of C and of U·n are formed from U only for vertices entering
 * S, so memory is O(n·smax), not O(n²). Float64 throughout. The real-time contract
 * (physcan/realtime.py): `block` (forces along probe centres, overwritten) and its one-step
 * form `step` never allocate or throw; `clear` lifts the probe off. Valid for displacements
 * under ~15 % of the object's diameter. A vertex without a response (`measured` 0: a zero
 * column) is contacted through the column of its stand-in, the nearest vertex with a response
 * (`standIn`), the two vertices' rows swapped — contact.py's `stand_in_of`, so a probe never
 * passes through the surface there.
 */
export class ContactSolver {
  readonly n: number;
  readonly smax: number;
  readonly radius: number;
  /** (3n,) positions, outward unit normals of the free vertices (level `def.level`). */
  readonly X: Float64Array;
  readonly N: Float64Array;
  readonly A: Float64Array;
  /** (3n,) displacement of every free vertex, m. */
  readonly u: Float64Array;
  /** Force on the probe (3,), N. */
  readonly force = new Float64Array(3);
  /** Active vertices (first `s`), their normal tractions λ (Pa). */
  readonly S: Int32Array;
  readonly lam: Float64Array;
  s = 0;
  saturated = false;
  /** (n,) the free vertex whose column a contact at i uses: i, or its stand-in where measured[i] = 0. */
  readonly standIn: Int32Array;
  private readonly U: Float32Array;
  private readonly Cdiag: Float64Array;
  private readonly Cinv: Float64Array;
  private readonly Gn: Float64Array;
  private readonly Gu: Float64Array;
  private readonly target: Float64Array;
  private readonly w: Float64Array;
  private readonly y: Float64Array;
  private readonly bcol: Float64Array;
  private readonly r2: Float64Array;
  private readonly b: Float64Array;
  private readonly disc: Float64Array;
  private readonly tlo: Float64Array;
  private readonly thi: Float64Array;
  private readonly z: Float64Array;
  private readonly pen: Float64Array;
  private readonly inS: Uint8Array;

  constructor(def: DeformationData, mesh: MeshData, radius?: number, maxContacts = 64) {
    const n = def.freeCount;
    this.n = n;
    this.U = def.U;
    const lv = mesh.levels[def.level];
    const V = mesh.vertices, F = lv.faces;
    const normals = ContactSolver.levelNormals(V, F, lv.vertexCount);
    this.X = new Float64Array(3 * n);
    this.N = new Float64Array(3 * n);
    this.A = Float64Array.from(def.vertexAreas);
    for (let j = 0; j < n; j++) {
      const v = def.freeIds[j];
      for (let c = 0; c < 3; c++) { this.X[3 * j + c] = V[3 * v + c]; this.N[3 * j + c] = normals[3 * v + c]; }
    }
    if (radius === undefined) {
      let sum = 0;
      for (let f = 0; f < F.length; f += 3) {
        const a = 3 * F[f], b = 3 * F[f + 1];
        const dx = V[a] - V[b], dy = V[a + 1] - V[b + 1], dz = V[a + 2] - V[b + 2];
        sum += Math.sqrt(dx * dx + dy * dy + dz * dz);
      }
      radius = 1.5 * (sum / (F.length / 3));
    }
    this.radius = radius;
    const smax = Math.min(maxContacts, n);
    this.smax = smax;
    this.S = new Int32Array(smax);
    this.lam = new Float64Array(smax);
    this.target = new Float64Array(smax);
    this.w = new Float64Array(smax);
    this.y = new Float64Array(smax);
    this.bcol = new Float64Array(smax);
    this.Cinv = new Float64Array(smax * smax);
    this.Gn = new Float64Array(n * smax);
    this.Gu = new Float64Array(3 * n * smax);
    this.u = new Float64Array(3 * n);
    this.r2 = new Float64Array(n); this.b = new Float64Array(n); this.disc = new Float64Array(n);
    this.tlo = new Float64Array(n); this.thi = new Float64Array(n); this.z = new Float64Array(n); this.pen = new Float64Array(n);
    this.inS = new Uint8Array(n);
    this.standIn = ContactSolver.standInOf(def.measured, this.X);
    // C_ii = Σ_c N_ic W[3i+c, i], W[r, i] = Σ_d U[r, 3i+d] N_id (contact.py's einsums); with a
    // stand-in k: W[3i+c, i] = Σ_d U[3k+c, 3k+d] N_id (rows of i and k swapped)
    this.Cdiag = new Float64Array(n);
    const N3 = 3 * n;
    for (let i = 0; i < n; i++) {
      let c2 = 0;
      const k = this.standIn[i];
      for (let c = 0; c < 3; c++) {
        const row = (3 * k + c) * N3 + 3 * k;
        const wv = this.U[row] * this.N[3 * i] + this.U[row + 1] * this.N[3 * i + 1] + this.U[row + 2] * this.N[3 * i + 2];
        c2 += wv * this.N[3 * i + c];
      }
      this.Cdiag[i] = c2;
    }
  }

  /**
   * (n,) for each free vertex: itself where measured > 0, else the nearest (Euclidean; lowest
   * index on a tie) vertex with measured > 0; itself when none has a response (contact.py's
   * `stand_in_of`).
   */
  static standInOf(measured: Uint8Array, X: Float64Array): Int32Array {
    const n = measured.length, out = new Int32Array(n);
    let any = false;
    for (let i = 0; i < n; i++) { out[i] = i; if (measured[i] > 0) any = true; }
    if (!any) return out;
    for (let i = 0; i < n; i++) {
      if (measured[i] > 0) continue;
      let best = -1, bd = Infinity;
      for (let j = 0; j < n; j++) {
        if (measured[j] === 0) continue;
        const dx = X[3 * i] - X[3 * j], dy = X[3 * i + 1] - X[3 * j + 1], dz = X[3 * i + 2] - X[3 * j + 2];
        const d = dx * dx + dy * dy + dz * dz;
        if (d < bd) { bd = d; best = j; }
      }
      out[i] = best;
    }
    return out;
  }

  /** Area-weighted unit normals (float64) of a level, as MultiresMesh.vertex_normals. */
  static levelNormals(V: Float32Array, F: Uint32Array, count: number): Float64Array {
    const n = new Float64Array(3 * count);
    VertexGraph.normalsInto(V, F, count, n);
    return n;
  }

  /** Back to the state the constructor gave: nothing in contact, zero force and displacement. */
  clear(): void {
    while (this.s > 0) this.remove(this.s - 1);
    this.saturated = false;
    this.u.fill(0);
    this.force.fill(0);
  }

  /**
   * Bordered growth of C⁻¹ by vertex i (Schur complement of the new diagonal). C is not
   * symmetric in general (C_ij A_i is: reciprocity), so its new row and column differ:
   * C' = [[C, b], [cᵀ, d]], w = C⁻¹ b, yᵀ = cᵀ C⁻¹, σ = d − cᵀ w,
   * C'⁻¹ = [[C⁻¹ + w yᵀ/σ, −w/σ], [−yᵀ/σ, 1/σ]] (contact.py's `_add`).
   */
  private add(i: number): void {
    const s = this.s, n = this.n, N3 = 3 * n, sm = this.smax;
    if (s >= sm) { this.saturated = true; return; }
    const { Cinv, Gn, Gu, w, y, S } = this;
    // Gu[:, s] = W[:, i] = U[:, 3i:3i+3] n_i (needed first: it holds the new column b of C)
    const U = this.U, N = this.N, gu = s * N3, gn = s * n;
    const n0 = N[3 * i], n1 = N[3 * i + 1], n2 = N[3 * i + 2], k = this.standIn[i];
    for (let r = 0; r < N3; r++) {
      const o = r * N3 + 3 * k;
      Gu[gu + r] = U[o] * n0 + U[o + 1] * n1 + U[o + 2] * n2;
    }
    if (k !== i) {                            // the stand-in's column: rows of i and k swapped
      for (let c = 0; c < 3; c++) {
        const t = Gu[gu + 3 * i + c]; Gu[gu + 3 * i + c] = Gu[gu + 3 * k + c]; Gu[gu + 3 * k + c] = t;
      }
    }
    let sch = this.Cdiag[i];
    if (s) {
      // b_q = C[S_q, i] = n_{S_q} · W[S_q, i];  c_q = C[i, S_q] = Gn[q, i]
      const b = this.bcol;
      for (let q = 0; q < s; q++) {
        const r = 3 * S[q];
        b[q] = Gu[gu + r] * N[r] + Gu[gu + r + 1] * N[r + 1] + Gu[gu + r + 2] * N[r + 2];
      }
      for (let a = 0; a < s; a++) {
        let t = 0, u = 0;
        for (let q = 0; q < s; q++) {
          t += Cinv[a * sm + q] * b[q];
          u += Gn[q * n + i] * Cinv[q * sm + a];
        }
        w[a] = t;
        y[a] = u;
      }
      let cw = 0;
      for (let q = 0; q < s; q++) cw += Gn[q * n + i] * w[q];
      sch -= cw;
    }
    if (!(sch > 0)) return;                   // dependent constraint: skip, never throw
    for (let a = 0; a < s; a++) for (let q = 0; q < s; q++) Cinv[a * sm + q] += (w[a] * y[q]) / sch;
    for (let a = 0; a < s; a++) {
      Cinv[a * sm + s] = w[a] * (-1.0 / sch);
      Cinv[s * sm + a] = y[a] * (-1.0 / sch);
    }
    Cinv[s * sm + s] = 1.0 / sch;
    S[s] = i;
    // Gn[:, s] = C[:, i] = (n_j · W[3j:3j+3, i])_j
    for (let j = 0; j < n; j++) {
      Gn[gn + j] = Gu[gu + 3 * j] * N[3 * j] + Gu[gu + 3 * j + 1] * N[3 * j + 1] + Gu[gu + 3 * j + 2] * N[3 * j + 2];
    }
    this.inS[i] = 1;
    this.s = s + 1;
  }

  /** Drop the k-th active vertex: swap it last, then C⁻¹ ← C⁻¹ − e fᵀ / g (e, f, g: its column, row, diagonal). */
  private remove(k: number): void {
    const last = this.s - 1, n = this.n, N3 = 3 * n, sm = this.smax;
    const { Cinv, Gn, Gu, S } = this;
    if (k !== last) {
      let t = S[k]; S[k] = S[last]; S[last] = t;
      for (let j = 0; j < n; j++) { t = Gn[k * n + j]; Gn[k * n + j] = Gn[last * n + j]; Gn[last * n + j] = t; }
      for (let r = 0; r < N3; r++) { t = Gu[k * N3 + r]; Gu[k * N3 + r] = Gu[last * N3 + r]; Gu[last * N3 + r] = t; }
      for (let q = 0; q < sm; q++) { t = Cinv[k * sm + q]; Cinv[k * sm + q] = Cinv[last * sm + q]; Cinv[last * sm + q] = t; }
      for (let q = 0; q < sm; q++) { t = Cinv[q * sm + k]; Cinv[q * sm + k] = Cinv[q * sm + last]; Cinv[q * sm + last] = t; }
    }
    const g = Cinv[last * sm + last];
    for (let a = 0; a < last; a++) {
      const ea = Cinv[a * sm + last];
      for (let q = 0; q < last; q++) Cinv[a * sm + q] -= (ea * Cinv[last * sm + q]) / g;
    }
    this.inS[S[last]] = 0;
    this.s = last;
  }

  private solveLam(): void {
    const s = this.s, sm = this.smax;
    for (let k = 0; k < s; k++) this.target[k] = this.tlo[this.S[k]];
    for (let a = 0; a < s; a++) {
      let t = 0;
      for (let q = 0; q < s; q++) t += this.Cinv[a * sm + q] * this.target[q];
      this.lam[a] = t;
    }
  }

  /**
   * One haptic step: probe centre (m) → force on the probe (N) in `force`; with
   * `displacement`, u = U_:S p_S into `u`. At most `maxChanges` single-vertex changes of S.
   */
  step(px: number, py: number, pz: number, displacement = true, maxChanges = 8): Float64Array {
    const n = this.n, { X, N, r2, b, disc, tlo, thi, z, pen, inS, lam, S, Gn } = this;
    const R2 = this.radius * this.radius;
    for (let j = 0; j < n; j++) {
      const dx = X[3 * j] - px, dy = X[3 * j + 1] - py, dz = X[3 * j + 2] - pz;
      r2[j] = dx * dx + dy * dy + dz * dz;
      b[j] = dx * N[3 * j] + dy * N[3 * j + 1] + dz * N[3 * j + 2];
      disc[j] = b[j] * b[j] - r2[j] + R2;
      const sq = Math.sqrt(Math.max(disc[j], 0));
      thi[j] = sq - b[j];
      tlo[j] = -b[j] - sq;
    }
    const eps = 1e-9 * this.radius;
    for (let it = 0; it < maxChanges; it++) {
      const s = this.s;
      if (s) {
        // as physcan/deformation/contact.py: first release a vertex whose normal line
        // misses the sphere, then one pulling (λ > 0) on the probe
        let kd = 0;
        for (let q = 1; q < s; q++) if (disc[S[q]] < disc[S[kd]]) kd = q;
        if (disc[S[kd]] <= 0) { this.remove(kd); continue; }
        this.solveLam();
        let k = 0;
        for (let q = 1; q < s; q++) if (lam[q] > lam[k]) k = q;
        if (lam[k] > 0) { this.remove(k); continue; }
        for (let j = 0; j < n; j++) {
          let t = 0;
          for (let q = 0; q < s; q++) t += Gn[q * n + j] * lam[q];
          z[j] = t;
        }
      } else z.fill(0);
      let best = 0;
      for (let j = 0; j < n; j++) {
        const p = disc[j] <= 0 || z[j] >= thi[j] || inS[j] ? 0 : z[j] - tlo[j];
        pen[j] = p;
        if (p > pen[best]) best = j;
      }
      if (pen[best] <= eps || this.saturated) break;
      this.add(best);
    }
    const s = this.s;
    this.solveLam();
    this.force[0] = 0; this.force[1] = 0; this.force[2] = 0;
    for (let k = 0; k < s; k++) {
      const i = S[k], f = this.A[i] * lam[k];
      this.force[0] -= f * N[3 * i]; this.force[1] -= f * N[3 * i + 1]; this.force[2] -= f * N[3 * i + 2];
    }
    if (displacement) {
      const N3 = 3 * n, u = this.u, Gu = this.Gu;
      for (let r = 0; r < N3; r++) {
        let t = 0;
        for (let q = 0; q < s; q++) t += Gu[q * N3 + r] * lam[q];
        u[r] = t;
      }
    }
    return this.force;
  }

  /**
   * Forces (3B,) N on the probe into `out` (overwritten; returned) along probe centres
   * `centres` (3B,) m; with `displacement`, `u` is refreshed once, at the block's last step.
   */
  block(centres: ArrayLike<number>, out: Float64Array, displacement = true, maxChanges = 8): Float64Array {
    const B = out.length / 3;
    for (let t = 0; t < B; t++) {
      const f = this.step(centres[3 * t], centres[3 * t + 1], centres[3 * t + 2], displacement && t === B - 1, maxChanges);
      out[3 * t] = f[0]; out[3 * t + 1] = f[1]; out[3 * t + 2] = f[2];
    }
    return out;
  }
}
