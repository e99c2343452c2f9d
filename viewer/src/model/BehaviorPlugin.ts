import type { GLTF, GLTFLoaderPlugin, GLTFParser } from 'three/examples/jsm/loaders/GLTFLoader.js';
import {
  BEHAVIOR_NAMES, BehaviorData, BehaviorName, ContactTextureData, DeformationData, DisplayData, MeshData, SoundData,
} from './BehaviorData';
import { checkModel } from './ModelCheck';

/** Extension name on the glTF root (docs/format.md). */
export const EXTENSION = 'PHYSCAN_behavior';

interface ArrayRef { accessor?: number; shape: number[] }
type TypedArray = Float32Array | Uint32Array | Uint16Array | Uint8Array | Int8Array;
type Ctor<T> = new (n: number) => T;
type Json = Record<string, any>;

/**
 * GLTFLoader plugin (`loader.register(p => new BehaviorPlugin(p))`) that reads the
 * `PHYSCAN_behavior` arrays in `afterRoot` through `parser.getDependency('accessor', i)`
 * and leaves a {@link BehaviorData} in `gltf.userData.physcan`. A file without the
 * extension, or without one behavior, is not an error: what is absent is listed in
 * `missing`.
 */
export class BehaviorPlugin implements GLTFLoaderPlugin {
  readonly name = EXTENSION;
  private readonly parser: GLTFParser;

  constructor(parser: GLTFParser) {
    this.parser = parser;
  }

  async afterRoot(result: GLTF): Promise<void> {
    const ext: Json | undefined = this.parser.json.extensions?.[EXTENSION];
    if (!ext) {
      result.userData.physcan = {
        version: '', name: '', mesh: null, deformation: null, contactTexture: null, sound: null,
        provenance: {}, missing: [...BEHAVIOR_NAMES],
      } satisfies BehaviorData;
      return;
    }
    const [mesh, deformation, contactTexture, sound, display] = await Promise.all([
      ext.mesh ? this.readMesh(ext.mesh) : null,
      ext.deformation ? this.readDeformation(ext.deformation) : null,
      ext.contact_texture ? this.readContactTexture(ext.contact_texture) : null,
      ext.sound ? this.readSound(ext.sound) : null,
      ext.display ? this.readDisplay(ext.display) : null,
    ]);
    const present: Record<BehaviorName, unknown> = { deformation, contact_texture: contactTexture, sound };
    result.userData.physcan = {
      version: String(ext.version ?? ''), name: String(ext.name ?? ''), mesh, deformation, contactTexture, sound, display,
      provenance: ext.provenance ?? {}, missing: BEHAVIOR_NAMES.filter((b) => present[b] === null),
    } satisfies BehaviorData;
    checkModel(result.userData.physcan);   // clamps or drops what cannot play (ModelCheck.ts)
  }

  /** The typed array behind an extension reference (a zero-length one for an empty array). */
  private async array<T extends TypedArray>(ref: ArrayRef, ctor: Ctor<T>): Promise<T> {
    if (ref.accessor === undefined) return new ctor(0);
    const attr = await this.parser.getDependency('accessor', ref.accessor);
    const a = attr.array as TypedArray;
    if (!(a instanceof ctor)) throw new Error(`${EXTENSION}: accessor ${ref.accessor} is not ${ctor.name}`);
    return a as T;
  }

  private async readMesh(m: Json): Promise<MeshData> {
    const vertices = await this.array(m.vertices, Float32Array);
    const levels = await Promise.all((m.levels as Json[]).map(async (l) => ({
      faces: await this.array(l.faces, Uint32Array), vertexCount: Number(l.vertex_count),
    })));
    const toMeshVertex = m.render ? await this.array(m.render.to_mesh_vertex, Uint32Array) : null;
    const vertexColors = m.vertex_colors ? await this.array(m.vertex_colors, Float32Array) : null;
    return { source: String(m.source), vertices, levels, toMeshVertex, vertexColors };
  }

  /** The display surface's binding (its positions, faces and look are the glTF primitive's). */
  private async readDisplay(d: Json): Promise<DisplayData> {
    if (d.version !== '1.0') throw new Error(`${EXTENSION}: display version ${d.version} unknown (this viewer reads 1.0)`);
    const [face, bary] = await Promise.all([this.array(d.face, Uint32Array), this.array(d.bary, Float32Array)]);
    return { face, bary, vertexCount: face.length, hasAppearance: !!(d.vertex_colors || d.texture_png) };
  }

  private async readDeformation(d: Json): Promise<DeformationData> {
    const [freeIds, fixedIds, vertexAreas, U, measured] = await Promise.all([
      this.array(d.free_ids, Uint32Array), this.array(d.fixed_ids, Uint32Array),
      this.array(d.vertex_areas, Float32Array), this.greensU(d.U), this.array(d.measured, Uint8Array),
    ]);
    return { level: Number(d.level), freeIds, fixedIds, vertexAreas, U, measured, freeCount: freeIds.length,
      diagnostics: d.diagnostics ?? {} };
  }

  /**
   * U (3n × 3n, row-major float32) from a plain reference (format 1.0/1.1) or the compact
   * 1.2 object: stored block columns only, exact or int8 with a scale per `block_rows` rows
   * of each column, U[r, c] = q / 127 · block_scale[r / block_rows, c] (1.3: plus the
   * near field's int8 residual, `addNearField`)
   * (physcan/modelfile/greens.py; docs/format.md).
   */
  private async greensU(ref: Json): Promise<Float32Array> {
    if (ref.encoding === undefined) return this.array(ref as ArrayRef, Float32Array);
    const [rows, cols] = ref.shape as number[];
    const columns = await this.array(ref.columns, Uint32Array);
    const U = new Float32Array(rows * cols);
    const k3 = 3 * columns.length;
    if (k3 === 0) return U;
    if (ref.encoding === 'float32') {
      const v = await this.array(ref.values, Float32Array);
      for (let r = 0; r < rows; r++) {
        for (let s = 0; s < k3; s++) U[r * cols + 3 * columns[(s / 3) | 0] + (s % 3)] = v[r * k3 + s];
      }
      return U;
    }
    if (ref.encoding !== 'int8-block-scaled' && ref.encoding !== 'int8-near-refined') {
      throw new Error(`${EXTENSION}: U encoding ${ref.encoding} unknown`);
    }
    const [q, scale] = await Promise.all([this.array(ref.values, Int8Array), this.array(ref.block_scale, Float32Array)]);
    const blockRows = Number(ref.block_rows);
    for (let r = 0; r < rows; r++) {
      const srow = ((r / blockRows) | 0) * k3;
      for (let s = 0; s < k3; s++) {
        U[r * cols + 3 * columns[(s / 3) | 0] + (s % 3)] = q[r * k3 + s] * (scale[srow + s] / 127);
      }
    }
    if (ref.encoding === 'int8-near-refined') await this.addNearField(U, cols, columns, ref.near);
    return U;
  }

  /**
   * Format 1.3's near field: for stored column s, the pairs p in offsets[s] … offsets[s+1]
   * add U[3 rows[p] + a, 3 columns[s] + b] += values[p, 3a + b] / 127 · scale[3s + b]
   * (physcan/modelfile/greens.py; docs/format.md).
   */
  private async addNearField(U: Float32Array, cols: number, columns: Uint32Array, near: Json): Promise<void> {
    const [offsets, q, scale] = await Promise.all([
      this.array(near.offsets, Uint32Array), this.array(near.values, Int8Array), this.array(near.scale, Float32Array),
    ]);
    const rows = near.rows.accessor === undefined ? new Uint16Array(0)
      : ((await this.parser.getDependency('accessor', near.rows.accessor)).array as Uint16Array | Uint32Array);
    if (!(rows instanceof Uint16Array || rows instanceof Uint32Array)) throw new Error(`${EXTENSION}: near.rows not uint16/uint32`);
    for (let s = 0; s < columns.length; s++) {
      const c0 = 3 * columns[s];
      for (let p = offsets[s]; p < offsets[s + 1]; p++) {
        const r0 = 3 * rows[p];
        for (let ab = 0; ab < 9; ab++) {
          const b = ab % 3;
          U[(r0 + ((ab / 3) | 0)) * cols + c0 + b] += q[9 * p + ab] * (scale[3 * s + b] / 127);
        }
      }
    }
  }

  private async readContactTexture(c: Json): Promise<ContactTextureData> {
    const [vertexIds, mu, reflection, order, sigma, measured] = await Promise.all([
      this.array(c.vertex_ids, Uint32Array), this.array(c.mu, Float32Array), this.array(c.reflection, Float32Array),
      this.array(c.order, Uint8Array), this.array(c.sigma, Float32Array), this.array(c.measured, Uint8Array),
    ]);
    const shape = c.reflection.shape as number[];
    return { vertexIds, mu, reflection, maxOrder: shape.length > 1 ? shape[1] : 0, order, sigma,
      step: Number(c.step), measured, diagnostics: c.diagnostics ?? {} };
  }

  private async readSound(s: Json): Promise<SoundData> {
    const [frequencies, decayRates, gains, vertexIds, phases] = await Promise.all([
      this.array(s.frequencies, Float32Array), this.array(s.decay_rates, Float32Array),
      this.array(s.gains, Float32Array), this.array(s.vertex_ids, Uint32Array),
      s.phases ? this.array(s.phases, Float32Array) : null,
    ]);
    return { frequencies, decayRates, gains, phases, vertexIds, modeCount: frequencies.length,
      vertexCount: vertexIds.length, sampleRate: Number(s.sample_rate), diagnostics: s.diagnostics ?? {} };
  }
}
