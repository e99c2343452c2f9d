import type { SoundData } from './BehaviorData';
import type { VertexGraph } from './VertexGraph';

/**
 * Contact gains anywhere on the display mesh (paper §7: gains interpolated barycentrically
 * over the triangle under the contact). A display vertex uses its own gain column when it
 * was sampled, else the column of the nearest sampled vertex along mesh edges.
 * `at` writes into a preallocated (N,) array.
 */
export class GainField {
  /** (V,) column of `gains` each display vertex uses (−1: none reachable). */
  readonly column: Int32Array;
  readonly out: Float32Array;

  constructor(readonly sound: SoundData, graph: VertexGraph) {
    this.column = graph.nearestSource(sound.vertexIds);
    this.out = new Float32Array(sound.modeCount);
  }

  /** Gains (N,) at barycentric `b` over display vertices (i0, i1, i2); returns `out`. */
  at(i0: number, i1: number, i2: number, b0: number, b1: number, b2: number): Float32Array {
    const { gains, modeCount: N, vertexCount: K } = this.sound;
    const c0 = this.column[i0], c1 = this.column[i1], c2 = this.column[i2];
    for (let n = 0; n < N; n++) {
      const row = n * K;
      this.out[n] = (c0 >= 0 ? b0 * gains[row + c0] : 0) + (c1 >= 0 ? b1 * gains[row + c1] : 0)
        + (c2 >= 0 ? b2 * gains[row + c2] : 0);
    }
    return this.out;
  }

  /** Σ_n |a_nk| maximised over sampled vertices: an upper bound of the peak Pa per N·s. */
  peakBound(): number {
    const { gains, modeCount: N, vertexCount: K } = this.sound;
    let best = 0;
    for (let k = 0; k < K; k++) {
      let s = 0;
      for (let n = 0; n < N; n++) s += Math.abs(gains[n * K + k]);
      best = Math.max(best, s);
    }
    return best;
  }
}
