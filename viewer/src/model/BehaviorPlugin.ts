import type { GLTF, GLTFLoaderPlugin, GLTFParser } from 'three/examples/jsm/loaders/GLTFLoader.js';
import {
  BEHAVIOR_NAMES, BehaviorData, BehaviorName, ContactTextureData, DeformationData, MeshData, SoundData,
} from './BehaviorData';

/** Extension name on the glTF root (docs/format.md). */
export const EXTENSION = 'PHYSCAN_behavior';

interface ArrayRef { accessor?: number; shape: number[] }
type TypedArray = Float32Array | Uint32Array | Uint8Array;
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
    const [mesh, deformation, contactTexture, sound] = await Promise.all([
      ext.mesh ? this.readMesh(ext.mesh) : null,
      ext.deformation ? this.readDeformation(ext.deformation) : null,
      ext.contact_texture ? this.readContactTexture(ext.contact_texture) : null,
      ext.sound ? this.readSound(ext.sound) : null,
    ]);
    const present: Record<BehaviorName, unknown> = { deformation, contact_texture: contactTexture, sound };
    result.userData.physcan = {
      version: String(ext.version ?? ''), name: String(ext.name ?? ''), mesh, deformation, contactTexture, sound,
      provenance: ext.provenance ?? {}, missing: BEHAVIOR_NAMES.filter((b) => present[b] === null),
    } satisfies BehaviorData;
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
    return { source: String(m.source), vertices, levels, toMeshVertex };
  }

  private async readDeformation(d: Json): Promise<DeformationData> {
    const [freeIds, fixedIds, vertexAreas, U, measured] = await Promise.all([
      this.array(d.free_ids, Uint32Array), this.array(d.fixed_ids, Uint32Array),
      this.array(d.vertex_areas, Float32Array), this.array(d.U, Float32Array), this.array(d.measured, Uint8Array),
    ]);
    return { level: Number(d.level), freeIds, fixedIds, vertexAreas, U, measured, freeCount: freeIds.length,
      diagnostics: d.diagnostics ?? {} };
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
    const [frequencies, decayRates, gains, vertexIds] = await Promise.all([
      this.array(s.frequencies, Float32Array), this.array(s.decay_rates, Float32Array),
      this.array(s.gains, Float32Array), this.array(s.vertex_ids, Uint32Array),
    ]);
    return { frequencies, decayRates, gains, vertexIds, modeCount: frequencies.length,
      vertexCount: vertexIds.length, sampleRate: Number(s.sample_rate), diagnostics: s.diagnostics ?? {} };
  }
}
