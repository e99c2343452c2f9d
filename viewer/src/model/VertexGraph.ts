/**
 * Edge graph of a triangle mesh in CSR form, with the multi-source breadth-first search
 * the viewer uses to extend per-vertex data from sampled vertices to every vertex, and
 * the parent edges of odd vertices (subdivision connectivity, paper §4; the same rule as
 * physcan/deformation/topology.py: an odd vertex's parents are its two even neighbours).
 */
export class VertexGraph {
  readonly offsets: Int32Array;
  readonly neighbors: Int32Array;

  constructor(faces: Uint32Array, readonly vertexCount: number) {
    const deg = new Int32Array(vertexCount + 1);
    for (let f = 0; f < faces.length; f += 3) {
      for (let e = 0; e < 3; e++) {
        deg[faces[f + e]]++;
        deg[faces[f + ((e + 1) % 3)]]++;
      }
    }
    const off = new Int32Array(vertexCount + 1);
    for (let v = 0; v < vertexCount; v++) off[v + 1] = off[v] + deg[v];
    const fill = off.slice(0, vertexCount);
    const nb = new Int32Array(off[vertexCount]);
    for (let f = 0; f < faces.length; f += 3) {
      for (let e = 0; e < 3; e++) {
        const a = faces[f + e], b = faces[f + ((e + 1) % 3)];
        nb[fill[a]++] = b;
        nb[fill[b]++] = a;
      }
    }
    this.offsets = off;
    this.neighbors = nb; // each edge appears twice per adjacent face; harmless for BFS
  }

  /** For each vertex, the index (into `sources`) of the nearest source in hops (−1 if none). */
  nearestSource(sources: Uint32Array): Int32Array {
    const V = this.vertexCount;
    const out = new Int32Array(V).fill(-1);
    const queue = new Int32Array(V);
    let head = 0, tail = 0;
    for (let k = 0; k < sources.length; k++) {
      const v = sources[k];
      if (v < V && out[v] < 0) {
        out[v] = k;
        queue[tail++] = v;
      }
    }
    while (head < tail) {
      const v = queue[head++];
      for (let j = this.offsets[v]; j < this.offsets[v + 1]; j++) {
        const w = this.neighbors[j];
        if (out[w] < 0) {
          out[w] = out[v];
          queue[tail++] = w;
        }
      }
    }
    return out;
  }

  /** Parents (2 per vertex, flattened) of vertices evenCount … V−1: their even neighbours. */
  oddParents(evenCount: number): Int32Array {
    const V = this.vertexCount;
    const out = new Int32Array(2 * Math.max(V - evenCount, 0));
    for (let v = evenCount; v < V; v++) {
      let found = 0;
      const o = 2 * (v - evenCount);
      for (let j = this.offsets[v]; j < this.offsets[v + 1] && found < 2; j++) {
        const w = this.neighbors[j];
        if (w < evenCount && (found === 0 || out[o] !== w)) out[o + found++] = w;
      }
      if (found === 1) out[o + 1] = out[o];
      if (found === 0) { out[o] = -1; out[o + 1] = -1; }
    }
    return out;
  }

  /** Area-weighted unit vertex normals (V·3) of the first `count` vertices of `faces`. */
  static normals(vertices: Float32Array, faces: Uint32Array, count: number): Float32Array {
    const n = new Float32Array(3 * count);
    VertexGraph.normalsInto(vertices, faces, count, n);
    return n;
  }

  /** As `normals`, into a caller's array (no allocation: safe in the frame loop); a float64
   * target gives the contact solver MultiresMesh.vertex_normals to float64 precision. */
  static normalsInto(vertices: ArrayLike<number>, faces: ArrayLike<number>, count: number,
    n: Float32Array | Float64Array): void {
    n.fill(0, 0, 3 * count);
    for (let f = 0; f < faces.length; f += 3) {
      const a = 3 * faces[f], b = 3 * faces[f + 1], c = 3 * faces[f + 2];
      const ux = vertices[b] - vertices[a], uy = vertices[b + 1] - vertices[a + 1], uz = vertices[b + 2] - vertices[a + 2];
      const vx = vertices[c] - vertices[a], vy = vertices[c + 1] - vertices[a + 1], vz = vertices[c + 2] - vertices[a + 2];
      const x = uy * vz - uz * vy, y = uz * vx - ux * vz, z = ux * vy - uy * vx;
      n[a] += x; n[a + 1] += y; n[a + 2] += z;
      n[b] += x; n[b + 1] += y; n[b + 2] += z;
      n[c] += x; n[c + 1] += y; n[c + 2] += z;
    }
    for (let v = 0; v < 3 * count; v += 3) {
      const l = Math.sqrt(n[v] * n[v] + n[v + 1] * n[v + 1] + n[v + 2] * n[v + 2]) || 1;
      n[v] /= l; n[v + 1] /= l; n[v + 2] /= l;
    }
  }
}
