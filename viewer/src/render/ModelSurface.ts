import {
  BufferAttribute, BufferGeometry, Material, Mesh, MeshBasicMaterial, MeshStandardMaterial, Raycaster, Sphere, Vector3,
} from 'three';
import type { BehaviorData, MeshData } from '../model/BehaviorData';
import { VertexGraph } from '../model/VertexGraph';
import type { SurfaceHit } from '../modes/Mode';
import type { DisplacementField } from '../physics/DisplacementField';
import { DisplaySurface } from './DisplaySurface';

/**
 * The model's surface as the viewer draws and deforms it: the glTF primitive (split at
 * texture seams when the model has an atlas: `mesh.render`, docs/format.md), its own copies
 * of rest and live positions and normals, the display → model vertex map, and — for a
 * format-1.4 model — the drawn `DisplaySurface`, which follows the finest level (built from
 * the extension and not drawn). Normals and overlay colours are computed on the model's
 * V_L vertices and copied to the seam copies when these are drawn. Nothing here allocates
 * after construction (the frame loop calls `deform`).
 */
export class ModelSurface {
  /** The finest level's mesh (drawn unless there is a display surface). */
  readonly mesh: Mesh;
  /** The primitive (V_R vertices: split at texture seams when the model has an atlas). */
  readonly geometry: BufferGeometry;
  /**
   * A textured model's mesh on its V_L model vertices (indexed, shared corners; null without
   * an atlas): drawn whenever the texture is not shown (every overlay but the textured
   * surface), so the per-vertex work is V_L, not the atlas's up to 3 vertices per triangle.
   * Its attributes view the first V_L entries of the primitive's arrays (the same memory).
   */
  readonly vertexGeometry: BufferGeometry | null;
  readonly rest: Float32Array;
  readonly positions: Float32Array;
  readonly normals: Float32Array;
  /** Finest-level triangles on the model's vertices (the primitive's are split at texture seams). */
  readonly modelFaces: Uint32Array<ArrayBufferLike>;
  /** V_L: model vertices; primitive vertices k < V_L are model vertex k, seam copies follow. */
  readonly modelCount: number;
  /** (V_R,) model vertex of each primitive vertex (identity without a texture atlas). */
  readonly toModel: Uint32Array<ArrayBufferLike>;
  /** The drawn display surface of a format-1.4 model (null: `mesh` is drawn). */
  readonly display: DisplaySurface | null;
  /** The model as the viewer uses it (a display-surface model's `mesh.render` map dropped). */
  readonly model: BehaviorData;
  /** Per-vertex colours of the file (the first V_L), for the 'surface' overlay; null: none. */
  readonly baseColors: Float32Array | null;
  readonly boundingSphere: Sphere;
  private readonly originalMaterial: Material;
  private readonly hitList: { point: Vector3; face?: { a: number; b: number; c: number } | null; barycoord?: Vector3 }[] = [];

  constructor(found: Mesh, model: BehaviorData, name: string) {
    found.removeFromParent();
    // The file's node turns the z-up scan upright for y-up glTF viewers; this viewer works
    // in the scan's own z-up frame (camera.up = z), where every behavior array lives.
    found.position.set(0, 0, 0);
    found.quaternion.identity();
    found.scale.set(1, 1, 1);
    found.updateMatrixWorld();
    let mesh = found, displayMesh: Mesh | null = null;
    if (model.display && model.mesh) {   // draw the display surface; simulate on the finest level
      displayMesh = found;
      model = { ...model, mesh: { ...model.mesh, toMeshVertex: null } };
      mesh = ModelSurface.finestLevelMesh(model.mesh!);
    }
    this.model = model;
    const geom = mesh.geometry as BufferGeometry;
    if (!geom.index) throw new Error(`${name}: the mesh is not indexed`);
    const pos = geom.getAttribute('position') as BufferAttribute;
    const vm = ModelSurface.vertexMap(model, Uint32Array.from(geom.index.array as ArrayLike<number>), pos.count, name);
    this.toModel = vm.toModel;
    this.modelFaces = vm.modelFaces;
    this.modelCount = vm.modelCount;
    this.rest = new Float32Array(pos.array as Float32Array);
    this.positions = new Float32Array(this.rest);          // own copy: the loader shares accessor arrays
    geom.setAttribute('position', new BufferAttribute(this.positions, 3));
    this.normals = new Float32Array(3 * pos.count);
    this.mesh = mesh;
    this.geometry = geom;
    this.vertexGeometry = null;
    this.updateNormals();
    geom.setAttribute('normal', new BufferAttribute(this.normals, 3));
    const V = this.modelCount;
    this.baseColors = geom.getAttribute('color')   // primitive vertex k < V_L is model vertex k
      ? new Float32Array(((geom.getAttribute('color') as BufferAttribute).array as Float32Array).subarray(0, 3 * V)) : null;
    geom.setAttribute('color', new BufferAttribute(new Float32Array(3 * pos.count).fill(0.75), 3));
    this.originalMaterial = mesh.material as Material;
    geom.computeBoundingSphere();
    this.boundingSphere = geom.boundingSphere as Sphere;
    if (V < pos.count) {
      const vg = new BufferGeometry();
      vg.setIndex(new BufferAttribute(Uint32Array.from(this.modelFaces), 1));
      vg.setAttribute('position', new BufferAttribute(this.positions.subarray(0, 3 * V), 3));
      vg.setAttribute('normal', new BufferAttribute(this.normals.subarray(0, 3 * V), 3));
      vg.setAttribute('color', new BufferAttribute(((geom.getAttribute('color') as BufferAttribute).array as Float32Array).subarray(0, 3 * V), 3));
      vg.boundingSphere = this.boundingSphere.clone();
      this.vertexGeometry = vg;
    }
    this.display = displayMesh ? new DisplaySurface(displayMesh, model.display!, this.modelFaces, V, this.normals, name) : null;
  }

  /** What the scene shows: the display surface's mesh, or the model's. */
  get drawn(): Mesh {
    return this.display ? this.display.mesh : this.mesh;
  }

  dispose(): void {
    this.vertexGeometry?.dispose();
  }

  /** The finest level as an indexed mesh (a display-surface model's simulation surface, not drawn). */
  private static finestLevelMesh(m: MeshData): Mesh {
    const L = m.levels.length, V = m.levels[L - 1].vertexCount;
    const g = new BufferGeometry();
    g.setIndex(new BufferAttribute(Uint32Array.from(m.levels[L - 1].faces), 1));
    g.setAttribute('position', new BufferAttribute(new Float32Array(m.vertices.subarray(0, 3 * V)), 3));
    if (m.vertexColors && m.vertexColors.length >= 3 * V) {   // the 'surface' overlay where the display has no look of its own
      g.setAttribute('color', new BufferAttribute(new Float32Array(m.vertexColors.subarray(0, 3 * V)), 3));
    }
    return new Mesh(g, new MeshBasicMaterial());
  }

  /**
   * The primitive → model vertex map: `mesh.render.to_mesh_vertex` when the primitive splits
   * vertices at texture seams, else the identity; checked against the model's finest level.
   */
  private static vertexMap(model: BehaviorData, displayFaces: Uint32Array, displayCount: number, name: string):
    { toModel: Uint32Array<ArrayBufferLike>; modelFaces: Uint32Array<ArrayBufferLike>; modelCount: number } {
    const mesh = model.mesh, map = mesh?.toMeshVertex ?? null;
    const V = mesh ? mesh.levels[mesh.levels.length - 1].vertexCount : displayCount;
    if (map) {
      if (map.length !== displayCount || V > displayCount) {
        throw new Error(`${name}: mesh.render.to_mesh_vertex has ${map.length} entries for ${displayCount} `
          + `displayed vertices and ${V} model vertices; it must have one per displayed vertex`);
      }
      for (let k = 0; k < displayCount; k++) {
        if (k < V ? map[k] !== k : map[k] >= V) {
          throw new Error(`${name}: mesh.render.to_mesh_vertex[${k}] = ${map[k]}; allowed: ${k < V ? k : `< ${V}`}`);
        }
      }
      return { toModel: map, modelFaces: mesh!.levels[mesh!.levels.length - 1].faces, modelCount: V };
    }
    if (mesh && V !== displayCount) {
      throw new Error(`${name}: the mesh has ${displayCount} displayed vertices but ${V} model vertices and no mesh.render map`);
    }
    const toModel = new Uint32Array(displayCount);
    for (let k = 0; k < displayCount; k++) toModel[k] = k;
    return { toModel, modelFaces: displayFaces, modelCount: V };
  }

  /** Copy per-vertex triples (V_R·3) from each seam copy's model vertex (k ≥ V_L); no allocation. */
  spreadToCopies(a: Float32Array): void {
    const map = this.toModel;
    for (let k = this.modelCount; k < map.length; k++) {
      const m = 3 * map[k];
      a[3 * k] = a[m]; a[3 * k + 1] = a[m + 1]; a[3 * k + 2] = a[m + 2];
    }
  }

  /** True when the drawn geometry is the split primitive (seam copies must be kept current). */
  private get copiesShown(): boolean {
    return !this.vertexGeometry || this.mesh.geometry !== this.vertexGeometry;
  }

  /** Normals of the model mesh at the current positions, copied to seam copies when they are drawn. */
  private updateNormals(): void {
    VertexGraph.normalsInto(this.positions, this.modelFaces, this.modelCount, this.normals);
    if (this.copiesShown) this.spreadToCopies(this.normals);
  }

  /** Positions and normals changed: upload them for the drawn geometry. */
  private markMoved(): void {
    const g = this.mesh.geometry as BufferGeometry;
    g.getAttribute('position').needsUpdate = true;
    g.getAttribute('normal').needsUpdate = true;
  }

  /**
   * Show per-model-vertex `colors` (V_L·3) of overlay `surface`/other: the textured material
   * for a textured surface, else `vertexMaterial` on the model-vertex geometry.
   */
  showColors(colors: Float32Array, surface: boolean, vertexMaterial: Material): void {
    const attr = this.geometry.getAttribute('color') as BufferAttribute;
    (attr.array as Float32Array).set(colors);    // model vertex colours into primitive k < V_L …
    this.spreadToCopies(attr.array as Float32Array);   // … and each seam copy from its vertex
    attr.needsUpdate = true;
    const textured = surface && (this.originalMaterial as MeshStandardMaterial | null)?.map;
    this.mesh.material = textured ? this.originalMaterial : vertexMaterial;
    const g = textured || !this.vertexGeometry ? this.geometry : this.vertexGeometry;
    if (this.mesh.geometry !== g) {
      this.mesh.geometry = g;
      // the arrays may have moved while this geometry was not drawn: bring copies and GL buffers up to date
      if (g === this.geometry) {   // a seam copy sits where its model vertex is (rest and displacement)
        this.spreadToCopies(this.positions);
        this.spreadToCopies(this.normals);
      }
      g.getAttribute('position').needsUpdate = true;
      g.getAttribute('normal').needsUpdate = true;
    }
    (g.getAttribute('color') as BufferAttribute).needsUpdate = true;
    this.display?.showColors(colors, surface, vertexMaterial);
  }

  /** Surface point under `raycaster`'s ray into `out` (face ids are model vertex ids); false on a miss. */
  pick(raycaster: Raycaster, out: SurfaceHit): boolean {
    if (this.display) return this.display.pick(raycaster, out);
    this.hitList.length = 0;
    raycaster.intersectObject(this.mesh, false, this.hitList as never);
    const h = this.hitList[0];
    if (!h || !h.face || !h.barycoord) return false;
    out.x = h.point.x; out.y = h.point.y; out.z = h.point.z;
    const map = this.toModel;   // primitive vertex → model vertex (texture seams)
    out.i0 = map[h.face.a]; out.i1 = map[h.face.b]; out.i2 = map[h.face.c];
    out.b0 = h.barycoord.x; out.b1 = h.barycoord.y; out.b2 = h.barycoord.z;
    return true;
  }

  /** Deform by the field's current displacement (`field.prolong` done); returns max |u| (m). */
  deform(field: DisplacementField): number {
    const maxU = field.apply(this.rest, this.positions, 1, this.copiesShown ? Infinity : this.modelCount);
    this.updateNormals();
    this.display?.follow(field.u, this.normals);
    this.markMoved();
    return maxU;
  }

  /** Back to the rest shape. */
  restore(): void {
    this.positions.set(this.rest);
    this.updateNormals();
    this.display?.restore();
    this.markMoved();
  }
}
