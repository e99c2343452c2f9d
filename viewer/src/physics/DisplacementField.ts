import type { DeformationData, MeshData } from '../model/BehaviorData';
import { VertexGraph } from '../model/VertexGraph';

/**
 * Carries displacements of the deformation level's free vertices (3n,) to every model
 * vertex (V_L, 3): fixed and unmodelled vertices stay put, and each finer odd vertex moves
 * with the mean of its parent edge (the multiresolution prolongation of paper §4–5).
 * Writes rest + u into a caller's position array per display vertex, from its model vertex
 * (`mesh.toMeshVertex`: every seam copy of a textured model moves with its vertex);
 * preallocated, no allocation per call.
 */
export class DisplacementField {
  /** V_L: model vertices of the finest level. */
  readonly modelCount: number;
  /** V_R: display (glTF primitive) vertices; V_L without a render map. */
  readonly displayCount: number;
  /** (V_L·3) displacement of every model vertex, m. */
  readonly u: Float64Array;
  /** (V_R,) model vertex of each display vertex, or null (identity). */
  private readonly toModel: Uint32Array | null;
  /** (V_l,) index into free ids, or −1. */
  private readonly freeIndex: Int32Array;
  private readonly levelCount: number;
  private readonly parents: { even: number; count: number; pairs: Int32Array }[] = [];

  constructor(mesh: MeshData, def: DeformationData) {
    const L = mesh.levels.length;
    this.modelCount = mesh.levels[L - 1].vertexCount;
    this.toModel = mesh.toMeshVertex;
    this.displayCount = this.toModel ? this.toModel.length : this.modelCount;
    this.levelCount = mesh.levels[def.level].vertexCount;
    this.u = new Float64Array(3 * this.modelCount);
    this.freeIndex = new Int32Array(this.levelCount).fill(-1);
    for (let i = 0; i < def.freeIds.length; i++) this.freeIndex[def.freeIds[i]] = i;
    for (let l = def.level + 1; l < L; l++) {
      const even = mesh.levels[l - 1].vertexCount;
      const count = mesh.levels[l].vertexCount;
      const g = new VertexGraph(mesh.levels[l].faces, count);
      this.parents.push({ even, count, pairs: g.oddParents(even) });
    }
  }

  /** Fill `u` from free-vertex displacements `uFree` (3n,). */
  prolong(uFree: Float64Array): void {
    const u = this.u;
    for (let v = 0; v < this.levelCount; v++) {
      const i = this.freeIndex[v];
      if (i >= 0) {
        u[3 * v] = uFree[3 * i]; u[3 * v + 1] = uFree[3 * i + 1]; u[3 * v + 2] = uFree[3 * i + 2];
      } else {
        u[3 * v] = 0; u[3 * v + 1] = 0; u[3 * v + 2] = 0;
      }
    }
    for (let q = 0; q < this.parents.length; q++) {
      const { even, count, pairs } = this.parents[q];
      for (let v = even; v < count; v++) {
        const a = pairs[2 * (v - even)], b = pairs[2 * (v - even) + 1];
        for (let c = 0; c < 3; c++) u[3 * v + c] = a < 0 ? 0 : 0.5 * (u[3 * a + c] + u[3 * b + c]);
      }
    }
  }

  /**
   * positions = rest + scale·u[toModel] (both (V_R·3), display vertices) for the first `count`
   * display vertices (V_L: the model vertices only, when the seam copies are not drawn);
   * returns max |u| in m.
   */
  apply(rest: Float32Array, positions: Float32Array, scale = 1, count = this.displayCount): number {
    let max2 = 0;
    const u = this.u, map = this.toModel, K = Math.min(count, this.displayCount);
    for (let k = 0; k < K; k++) {
      const m = map ? map[k] : k;
      const x = u[3 * m], y = u[3 * m + 1], z = u[3 * m + 2];
      positions[3 * k] = rest[3 * k] + scale * x;
      positions[3 * k + 1] = rest[3 * k + 1] + scale * y;
      positions[3 * k + 2] = rest[3 * k + 2] + scale * z;
      const q = x * x + y * y + z * z;
      if (q > max2) max2 = q;
    }
    return Math.sqrt(max2);
  }
}
