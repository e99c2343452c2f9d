/**
 * The behavior model as the viewer holds it: typed arrays straight from the .glb's
 * `PHYSCAN_behavior` extension (docs/format.md). Matrices are numpy C order (row-major):
 * `gains[n * K + k]`, `U[(3i + a) * 3n + 3j + b]`, `reflection[k * P + i]`.
 * Units are SI as in the Python dataclasses (the model.py of each physcan modality).
 */

export interface MeshLevel {
  /** (F, 3) triangle vertex ids, flattened. */
  faces: Uint32Array;
  vertexCount: number;
}

export interface MeshData {
  source: string;
  /** (V_L, 3) positions of the finest level, m, flattened. */
  vertices: Float32Array;
  levels: MeshLevel[];
  /**
   * (V_R,) model vertex of each glTF primitive vertex (`mesh.render.to_mesh_vertex`, present
   * with a per-corner texture atlas: vertices split at seams, identity for the first V_L);
   * null when the primitive's vertices are the model's vertices.
   */
  toMeshVertex: Uint32Array | null;
  /** (V_L, 3) linear RGB per model vertex (`mesh.vertex_colors`), when the file has them. */
  vertexColors?: Float32Array | null;
}

export interface SoundData {
  /** (N,) Hz */ frequencies: Float32Array;
  /** (N,) 1/s */ decayRates: Float32Array;
  /** (N, K) Pa/(N·s), row-major */ gains: Float32Array;
  /** (N, K) rad, row-major: phase φ of each complex residue a·e^{iφ} (format 1.1); null: real gains (Eq. 3) */
  phases: Float32Array | null;
  /** (K,) sampled vertex ids */ vertexIds: Uint32Array;
  modeCount: number;
  vertexCount: number;
  sampleRate: number;
  diagnostics: Record<string, unknown>;
}

export interface DeformationData {
  level: number;
  /** (n,) free vertex ids at `level` */ freeIds: Uint32Array;
  /** (n_f,) fixed vertex ids */ fixedIds: Uint32Array;
  /** (n,) m² */ vertexAreas: Float32Array;
  /** (3n, 3n) m/Pa, row-major */ U: Float32Array;
  /** (n,) 2 measured, 1 inferred, 0 filled */ measured: Uint8Array;
  freeCount: number;
  diagnostics: Record<string, unknown>;
}

export interface ContactTextureData {
  /** (K,) vertex ids */ vertexIds: Uint32Array;
  /** (K,) Coulomb μ */ mu: Float32Array;
  /** (K, P) reflection coefficients in (−1, 1), row-major */ reflection: Float32Array;
  maxOrder: number;
  /** (K,) AR order */ order: Uint8Array;
  /** (K,) innovation std of μ̃ */ sigma: Float32Array;
  /** spatial step Δ, m */ step: number;
  /** (K,) 1 rubbed, 0 interpolated */ measured: Uint8Array;
  diagnostics: Record<string, unknown>;
}

/**
 * The display surface (format 1.4, `display`): the mesh drawn in place of the finest level
 * (a user mesh's own detail), each vertex d bound to the closest point of the finest level:
 * value(d) = Σ_k bary[3d + k] · value(levels[L].faces[3 face[d] + k]) (docs/format.md).
 */
export interface DisplayData {
  /** (D,) finest-level face of each display vertex. */ face: Uint32Array;
  /** (D, 3) corner weights, ≥ 0, rows summing to 1. */ bary: Float32Array;
  vertexCount: number;
  /** True when the file's display has its own colours or texture (shown as the surface overlay). */
  hasAppearance: boolean;
}

/** Names of the behaviors a physcan model may hold, as in the extension. */
export const BEHAVIOR_NAMES = ['deformation', 'contact_texture', 'sound'] as const;
export type BehaviorName = (typeof BEHAVIOR_NAMES)[number];

export interface BehaviorData {
  version: string;
  name: string;
  mesh: MeshData | null;
  deformation: DeformationData | null;
  contactTexture: ContactTextureData | null;
  sound: SoundData | null;
  /** The display surface (null: the finest level is drawn). */
  display?: DisplayData | null;
  provenance: Record<string, unknown>;
  /** Behaviors this file lacks (shown instead of failing). */
  missing: BehaviorName[];
}
