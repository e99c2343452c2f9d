import { BufferAttribute, BufferGeometry, Material, Mesh, MeshStandardMaterial, Raycaster } from 'three';
import type { DisplayData } from '../model/BehaviorData';
import type { SurfaceHit } from '../modes/Mode';
import { DisplayMap } from './DisplayMap';

/**
 * The drawn display surface of a format-1.4 model (a user mesh's own detail and look): the
 * glTF primitive, following the model mesh (finest level) through its barycentric binding
 * (`DisplayMap`). The model mesh stays the viewer's simulation surface (solver, overlays,
 * graph searches) but is not drawn; each change to it is carried here:
 * positions = rest + Σ w·u, normals = rest normal turned by the interpolated change of the
 * model's normals, overlay colours = Σ w·colour. The 'surface' overlay shows the file's own
 * colours or texture. No allocation after construction.
 */
export class DisplaySurface {
  readonly map: DisplayMap;
  readonly geometry: BufferGeometry;
  readonly rest: Float32Array;
  readonly positions: Float32Array;
  private readonly restNormals: Float32Array;
  private readonly normals: Float32Array;
  /** (D·3) the model's rest normals interpolated (subtracted from the live ones). */
  private readonly restModelNormals: Float32Array;
  private readonly scratch: Float32Array;
  private readonly colors: Float32Array;
  private readonly ownColors: Float32Array | null;
  private readonly ownMaterial: Material;
  private readonly hits: { face?: { a: number; b: number; c: number } | null; barycoord?: { x: number; y: number; z: number }; point: { x: number; y: number; z: number } }[] = [];

  constructor(readonly mesh: Mesh, display: DisplayData, finestFaces: Uint32Array, modelCount: number,
    modelRestNormals: Float32Array, name: string) {
    const g = mesh.geometry as BufferGeometry;
    if (!g.index) throw new Error(`${name}: the display mesh is not indexed`);
    const pos = g.getAttribute('position') as BufferAttribute;
    if (pos.count !== display.vertexCount) {
      throw new Error(`${name}: the display mesh has ${pos.count} vertices but display.face has ${display.vertexCount}; `
        + 'they must be equal (one binding per drawn vertex)');
    }
    this.map = new DisplayMap(display, finestFaces, modelCount);
    const D = pos.count;
    this.rest = new Float32Array(pos.array as Float32Array);
    this.positions = new Float32Array(this.rest);           // own copies: the loader shares accessor arrays
    if (!g.getAttribute('normal')) g.computeVertexNormals();
    this.restNormals = new Float32Array((g.getAttribute('normal') as BufferAttribute).array as Float32Array);
    this.normals = new Float32Array(this.restNormals);
    this.restModelNormals = new Float32Array(3 * D);
    this.map.triples(modelRestNormals, this.restModelNormals);
    this.scratch = new Float32Array(3 * D);
    const c = g.getAttribute('color') as BufferAttribute | undefined;
    this.ownColors = c && c.itemSize === 3 ? new Float32Array(c.array as Float32Array) : null;
    this.colors = new Float32Array(3 * D).fill(0.75);
    g.setAttribute('position', new BufferAttribute(this.positions, 3));
    g.setAttribute('normal', new BufferAttribute(this.normals, 3));
    g.setAttribute('color', new BufferAttribute(this.colors, 3));
    g.computeBoundingSphere();
    this.geometry = g;
    this.ownMaterial = mesh.material as Material;
  }

  /** True when the file's material draws a texture. */
  get textured(): boolean {
    return !!(this.ownMaterial as MeshStandardMaterial).map;
  }

  /** Follow the model: `u` (V_L·3) model-vertex displacement, `modelNormals` (V_L·3) its live normals. */
  follow(u: ArrayLike<number>, modelNormals: ArrayLike<number>): void {
    this.map.triples(u, this.positions, this.rest);
    const s = this.scratch, n = this.normals, r = this.restNormals, r0 = this.restModelNormals;
    this.map.triples(modelNormals, s);
    for (let i = 0; i < n.length; i += 3) {
      const x = r[i] + s[i] - r0[i], y = r[i + 1] + s[i + 1] - r0[i + 1], z = r[i + 2] + s[i + 2] - r0[i + 2];
      const l = Math.sqrt(x * x + y * y + z * z) || 1;
      n[i] = x / l; n[i + 1] = y / l; n[i + 2] = z / l;
    }
    this.uploadShape();
  }

  /** Back to the rest shape. */
  restore(): void {
    this.positions.set(this.rest);
    this.normals.set(this.restNormals);
    this.uploadShape();
  }

  private uploadShape(): void {
    this.geometry.getAttribute('position').needsUpdate = true;
    this.geometry.getAttribute('normal').needsUpdate = true;
  }

  /**
   * Show an overlay: `modelColors` (V_L·3) interpolated, or for the surface (`surface` true)
   * the file's own look — its texture (own material) or colours — when it has one.
   * `overlayMaterial` draws vertex colours.
   */
  showColors(modelColors: ArrayLike<number>, surface: boolean, overlayMaterial: Material): void {
    const own = surface && (this.textured || this.ownColors !== null);
    if (own && this.ownColors) this.colors.set(this.ownColors);
    else this.map.triples(modelColors, this.colors);
    this.mesh.material = own && this.textured ? this.ownMaterial : overlayMaterial;
    this.geometry.getAttribute('color').needsUpdate = true;
  }

  /** The surface point under `raycaster`'s ray as a model hit (`DisplayMap.hitToModel`); false on a miss. */
  pick(raycaster: Raycaster, out: SurfaceHit): boolean {
    this.hits.length = 0;
    raycaster.intersectObject(this.mesh, false, this.hits as never);
    const h = this.hits[0];
    if (!h || !h.face || !h.barycoord) return false;
    out.x = h.point.x; out.y = h.point.y; out.z = h.point.z;
    this.map.hitToModel(h.face.a, h.face.b, h.face.c, h.barycoord.x, h.barycoord.y, h.barycoord.z, out);
    return true;
  }
}
