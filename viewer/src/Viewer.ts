import {
  AmbientLight, ArrowHelper, BufferAttribute, BufferGeometry, Color, DirectionalLight, Mesh, MeshStandardMaterial,
  Object3D, PerspectiveCamera, Ray, Raycaster, Scene, SphereGeometry, Sphere, Vector2, Vector3, WebGLRenderer,
  MeshBasicMaterial, MeshLambertMaterial, Material,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { AudioEngine } from './audio/AudioEngine';
import { BehaviorData, MeshData } from './model/BehaviorData';
import { BehaviorPlugin } from './model/BehaviorPlugin';
import { GainField } from './model/GainField';
import { ContactGains } from './audio/ContactGains';
import { VertexGraph } from './model/VertexGraph';
import { Mode, ModeHandler, SurfaceHit } from './modes/Mode';
import { PokeMode } from './modes/PokeMode';
import { RubMode } from './modes/RubMode';
import { TapMode } from './modes/TapMode';
import { ContactSolver } from './physics/ContactSolver';
import { DisplacementField } from './physics/DisplacementField';
import { RngNoise } from './physics/NoiseSource';
import { TextureRenderer } from './physics/TextureRenderer';
import { FpsMeter } from './ui/FpsMeter';
import { Overlay, OverlayColors } from './ui/OverlayColors';
import { Panel } from './ui/Panel';
import { Spectrum } from './ui/Spectrum';
import { RenderOptions, defaultRenderOptions } from './render/RenderOptions';
import { VertexLitMaterial } from './render/VertexLitMaterial';
import { DisplaySurface } from './render/DisplaySurface';

/** Seed of the live rub's noise (the tests pass their own noise stream). */
export const RUB_SEED = 1;

/**
 * The viewer: a three.js scene with one physcan model, the three modes, overlays, panel,
 * audio and frame-rate meter. The frame loop (`frame`) allocates nothing: deformation goes
 * through preallocated solver and field arrays into the existing position/normal buffers.
 * A textured model's display mesh splits vertices at texture seams (`mesh.render`,
 * docs/format.md): picking maps display vertices to model vertices through `toModel`,
 * normals and overlay colours are computed on the model mesh and copied to the seam copies.
 * A model with a display surface (format 1.4: a user mesh's own detail and look) draws that
 * instead: the model mesh (finest level) is built from the extension and not drawn, and the
 * `DisplaySurface` follows it (deformation, overlays) and takes the picks.
 */
export class Viewer {
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(40, 1, 0.001, 100);
  readonly controls: OrbitControls;
  readonly panel: Panel;
  readonly fps: FpsMeter;
  readonly audio: AudioEngine;
  readonly spectrum: Spectrum;
  readonly arrow = new ArrowHelper(new Vector3(0, 0, 1), new Vector3(), 0.05, 0xff5533);
  readonly marker = new Mesh(new SphereGeometry(1, 12, 8), new MeshBasicMaterial({ color: 0xff3322 }));
  readonly flatAr = new Float64Array(32);
  readonly handlers: Record<Mode, ModeHandler>;
  mode: Mode = 'tap';
  overlay: Overlay = 'surface';
  model: BehaviorData | null = null;
  fileName = '';
  mesh: Mesh | null = null;
  /** The display primitive (V_R vertices: split at texture seams when the model has an atlas). */
  geometry: BufferGeometry | null = null;
  /**
   * A textured model's mesh on its V_L model vertices (indexed, shared corners; null without
   * an atlas): drawn whenever the texture is not shown (every overlay but the textured
   * surface), so the per-vertex work is V_L, not the atlas's up to 3 vertices per triangle.
   * Its attributes view the first V_L entries of the display arrays (the same memory).
   */
  vertexGeometry: BufferGeometry | null = null;
  rest = new Float32Array(0);
  positions = new Float32Array(0);
  private normals = new Float32Array(0);
  /** Finest-level triangles on the model's vertices (the display's are split at texture seams). */
  private modelFaces: Uint32Array<ArrayBufferLike> = new Uint32Array(0);
  /** V_L: model vertices; display vertices k < V_L are model vertex k, seam copies follow. */
  modelCount = 0;
  /** (V_R,) model vertex of each display vertex (identity without a texture atlas). */
  toModel: Uint32Array<ArrayBufferLike> = new Uint32Array(0);
  diameter = 1;
  overlays: OverlayColors | null = null;
  /** The drawn display surface of a format-1.4 model (null: the model mesh is drawn). */
  display: DisplaySurface | null = null;
  gainField: GainField | null = null;
  /** The contact's complex gains (amplitude and phase; real for a model without phases). */
  contactGains: ContactGains | null = null;
  /** Play the model's phases (false: the paper's real gains, Eq. 3; `?gains=real`). */
  usePhases = true;
  solver: ContactSolver | null = null;
  field: DisplacementField | null = null;
  texture: TextureRenderer | null = null;
  /** (V_L,) texture row of each model vertex: the nearest textured vertex along mesh edges (−1: none). */
  textureRows: Int32Array<ArrayBufferLike> = new Int32Array(0);
  /** How this viewer draws (RenderOptions: cheap defaults on a software rasteriser). */
  readonly options: RenderOptions;
  private readonly vertexMaterial: Material;
  private originalMaterial: Material | null = null;
  private readonly raycaster = new Raycaster();
  private readonly ndc = new Vector2();
  private readonly hitList: { point: Vector3; face?: { a: number; b: number; c: number } | null; barycoord?: Vector3 }[] = [];
  private capturing = false;
  private readoutAt = 0;
  private pendingReadout = '';
  /** Called after each frame (tests and the benchmark). */
  /** Called at the start of every loop iteration while set (drawn or not); keeps the loop running. */
  onFrame: ((now: number) => void) | null = null;

  constructor(readonly canvas: HTMLCanvasElement, panelRoot: HTMLElement, readonly processorUrl: string,
    options?: RenderOptions) {
    this.options = options ?? defaultRenderOptions(Viewer.softwareGl());
    const o = this.options;
    this.renderer = new WebGLRenderer({ canvas, antialias: o.antialias, powerPreference: 'high-performance' });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, o.maxPixelRatio));
    this.scene.background = new Color(0x20242a);
    this.camera.up.set(0, 0, 1);
    const ambient = new AmbientLight(0xffffff, 0.7);
    const sun = new DirectionalLight(0xffffff, 2.2);
    sun.position.set(1, -1.5, 2);      // toward the light from the origin (its target)
    this.scene.add(ambient, sun);
    this.vertexMaterial = o.material === 'vertexlit'
      ? new VertexLitMaterial(sun.position, sun.color.clone().multiplyScalar(sun.intensity),
        ambient.color.clone().multiplyScalar(ambient.intensity))
      : o.material === 'lambert' ? new MeshLambertMaterial({ vertexColors: true })
        : new MeshStandardMaterial({ vertexColors: true, roughness: 0.8, metalness: 0 });
    this.arrow.visible = false;
    this.marker.visible = false;
    this.scene.add(this.arrow, this.marker);
    this.controls = new OrbitControls(this.camera, canvas);
    this.panel = new Panel(panelRoot);
    this.fps = new FpsMeter(this.panel.fps);
    this.audio = new AudioEngine(processorUrl);
    this.spectrum = new Spectrum(this.panel.spectrum);
    this.handlers = { tap: new TapMode(this), poke: new PokeMode(this), rub: new RubMode(this) };
    this.panel.onMode = (m) => this.setMode(m);
    this.panel.onOverlay = (o) => this.setOverlay(o);
    this.panel.setMode(this.mode);
    canvas.addEventListener('pointerdown', (e) => { this.pointerDown(e); this.invalidate(); });
    canvas.addEventListener('pointermove', (e) => {
      if (!this.capturing) return;
      this.handlers[this.mode].move(e);
      this.invalidate();
    });
    window.addEventListener('pointerup', (e) => { if (this.capturing) { this.pointerUp(e); this.invalidate(); } });
    window.addEventListener('resize', () => this.resize());
    this.controls.addEventListener('change', () => this.invalidate());
    this.resize();
  }

  /**
   * Render on demand: the scene is drawn in the next animation frame only after something
   * changed (camera, deformation, overlay, mode, marker or arrow), and the animation loop
   * itself stops when nothing is left to do — an idle viewer costs no CPU that the
   * AudioWorklet could need. Every change to what is shown calls this.
   */
  invalidate(): void {
    this.needsRender = true;
    this.wake();
  }

  /** Run the animation loop (without forcing a redraw): a mode or the spectrum has work. */
  wake(): void {
    if (this.looping) return;
    this.looping = true;
    this.renderer.setAnimationLoop(this.frameCallback);
  }

  /** Sound was started: keep the loop running for the live spectrum while it plays. */
  soundStarted(): void {
    this.spectrum.wake();
    this.wake();
  }

  /** Frames drawn since the page loaded (render on demand: idle frames are not drawn). */
  renders = 0;
  private needsRender = false;
  private looping = false;
  private readonly frameCallback = (t: number): void => this.frame(t);

  /** True on a software rasteriser (SwiftShader: headless Chromium), where MSAA costs most of a frame. */
  static softwareGl(): boolean {
    const gl = document.createElement('canvas').getContext('webgl2');
    const info = gl?.getExtension('WEBGL_debug_renderer_info');
    const name = info ? String(gl!.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
    return /swiftshader|llvmpipe|software/i.test(name);
  }

  resize(): void {
    const w = this.canvas.clientWidth || 800, h = this.canvas.clientHeight || 600;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.invalidate();
  }

  /** Load a .glb from a URL or from bytes (drag-and-drop). */
  async load(source: string | ArrayBuffer, name: string): Promise<BehaviorData> {
    this.panel.setStatus(`loading ${name}…`);
    const loader = new GLTFLoader();
    loader.register((parser) => new BehaviorPlugin(parser));
    const gltf = typeof source === 'string' ? await loader.loadAsync(source) : await loader.parseAsync(source, '');
    let found: Mesh | null = null;
    gltf.scene.traverse((o: Object3D) => { if (!found && (o as Mesh).isMesh) found = o as Mesh; });
    if (!found) throw new Error(`${name}: the file holds no triangle mesh`);
    this.install(found, gltf.userData.physcan as BehaviorData, name);
    return this.model!;
  }

  private install(mesh: Mesh, model: BehaviorData, name: string): void {
    this.handlers[this.mode].exit();
    if (this.mesh) this.scene.remove(this.mesh);
    if (this.display) this.scene.remove(this.display.mesh);
    this.display = null;
    mesh.removeFromParent();
    // The file's node turns the z-up scan upright for y-up glTF viewers; this viewer works
    // in the scan's own z-up frame (camera.up = z), where every behavior array lives.
    mesh.position.set(0, 0, 0);
    mesh.quaternion.identity();
    mesh.scale.set(1, 1, 1);
    mesh.updateMatrixWorld();
    let displayMesh: Mesh | null = null;
    if (model.display && model.mesh) {   // draw the display surface; simulate on the finest level
      displayMesh = mesh;
      model = { ...model, mesh: { ...model.mesh, toMeshVertex: null } };
      mesh = Viewer.modelMesh(model.mesh!);
    }
    const geom = mesh.geometry as BufferGeometry;
    if (!geom.index) throw new Error(`${name}: the mesh is not indexed`);
    const pos = geom.getAttribute('position') as BufferAttribute;
    this.setVertexMap(model, Uint32Array.from(geom.index.array as ArrayLike<number>), pos.count, name);
    this.rest = new Float32Array(pos.array as Float32Array);
    this.positions = new Float32Array(this.rest);          // own copy: the loader shares accessor arrays
    geom.setAttribute('position', new BufferAttribute(this.positions, 3));
    this.normals = new Float32Array(3 * pos.count);
    this.updateNormals();
    geom.setAttribute('normal', new BufferAttribute(this.normals, 3));
    const V = this.modelCount;
    const base = geom.getAttribute('color')   // display vertex k < V_L is model vertex k
      ? new Float32Array(((geom.getAttribute('color') as BufferAttribute).array as Float32Array).subarray(0, 3 * V)) : null;
    geom.setAttribute('color', new BufferAttribute(new Float32Array(3 * pos.count).fill(0.75), 3));
    this.originalMaterial = mesh.material as Material;
    this.mesh = mesh;
    this.geometry = geom;
    this.model = model;
    this.fileName = name;
    this.scene.add(displayMesh ?? mesh);
    geom.computeBoundingSphere();
    const bs = geom.boundingSphere as Sphere;
    this.vertexGeometry?.dispose();
    this.vertexGeometry = null;
    if (V < pos.count) {
      const vg = new BufferGeometry();
      vg.setIndex(new BufferAttribute(Uint32Array.from(this.modelFaces), 1));
      vg.setAttribute('position', new BufferAttribute(this.positions.subarray(0, 3 * V), 3));
      vg.setAttribute('normal', new BufferAttribute(this.normals.subarray(0, 3 * V), 3));
      vg.setAttribute('color', new BufferAttribute(((geom.getAttribute('color') as BufferAttribute).array as Float32Array).subarray(0, 3 * V), 3));
      vg.boundingSphere = bs.clone();
      this.vertexGeometry = vg;
    }
    this.diameter = 2 * bs.radius;
    this.marker.scale.setScalar(0.012 * this.diameter);
    this.frameCamera(bs);
    const g = new VertexGraph(this.modelFaces, V);
    this.gainField = model.sound && model.sound.vertexCount > 0 ? new GainField(model.sound, g) : null;
    this.contactGains = this.gainField ? new ContactGains(model.sound!, this.gainField, this.usePhases) : null;
    this.solver = model.deformation && model.mesh && model.deformation.freeCount > 0 ? new ContactSolver(model.deformation, model.mesh!) : null;
    this.field = this.solver ? new DisplacementField(model.mesh!, model.deformation!) : null;
    this.textureRows = model.contactTexture ? g.nearestSource(model.contactTexture.vertexIds) : new Int32Array(0);
    this.texture = model.contactTexture && model.contactTexture.vertexIds.length > 0
      ? new TextureRenderer(model.contactTexture, new RngNoise(RUB_SEED), this.textureRows) : null;
    this.overlays = new OverlayColors(model, this.modelFaces, V, base);
    this.display = displayMesh ? new DisplaySurface(displayMesh, model.display!, this.modelFaces, V, this.normals, name) : null;
    if (this.gainField) {
      const J1 = 2 * 0.01 * 1.0;  // the loudest 1 m/s tap maps to about a quarter of full scale
      this.audio.setModel(model.sound, 0.25 / Math.max(this.gainField.peakBound() * J1, 1e-12));
    } else this.audio.setModel(null, 1);
    this.setOverlay('surface');
    this.panel.showModel(model, name);
    this.panel.setStatus(`${name} loaded`);
    this.setMode(this.mode);
    this.invalidate();
  }

  /** The finest level as an indexed mesh (a display-surface model's simulation surface, not drawn). */
  private static modelMesh(m: MeshData): Mesh {
    const L = m.levels.length, V = m.levels[L - 1].vertexCount;
    const g = new BufferGeometry();
    g.setIndex(new BufferAttribute(Uint32Array.from(m.levels[L - 1].faces), 1));
    g.setAttribute('position', new BufferAttribute(new Float32Array(m.vertices.subarray(0, 3 * V)), 3));
    return new Mesh(g, new MeshBasicMaterial());
  }

  /**
   * The display → model vertex map: `mesh.render.to_mesh_vertex` when the primitive splits
   * vertices at texture seams, else the identity; checked against the model's finest level.
   */
  private setVertexMap(model: BehaviorData, displayFaces: Uint32Array, displayCount: number, name: string): void {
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
      this.toModel = map;
      this.modelFaces = mesh!.levels[mesh!.levels.length - 1].faces;
    } else {
      if (mesh && V !== displayCount) {
        throw new Error(`${name}: the mesh has ${displayCount} displayed vertices but ${V} model vertices and no mesh.render map`);
      }
      this.toModel = new Uint32Array(displayCount);
      for (let k = 0; k < displayCount; k++) this.toModel[k] = k;
      this.modelFaces = displayFaces;
    }
    this.modelCount = V;
  }

  /** Copy per-vertex triples (V_R·3) from each seam copy's model vertex (k ≥ V_L); no allocation. */
  spreadToCopies(a: Float32Array): void {
    const map = this.toModel;
    for (let k = this.modelCount; k < map.length; k++) {
      const m = 3 * map[k];
      a[3 * k] = a[m]; a[3 * k + 1] = a[m + 1]; a[3 * k + 2] = a[m + 2];
    }
  }

  /** True when the drawn geometry is the split display primitive (seam copies must be kept current). */
  private get copiesShown(): boolean {
    return !this.vertexGeometry || this.mesh?.geometry !== this.vertexGeometry;
  }

  /** Normals of the model mesh at the current positions, copied to seam copies when they are drawn. */
  private updateNormals(): void {
    VertexGraph.normalsInto(this.positions, this.modelFaces, this.modelCount, this.normals);
    if (this.copiesShown) this.spreadToCopies(this.normals);
  }

  /** Positions and normals changed: upload them for the drawn geometry. */
  private markMoved(): void {
    const g = this.mesh?.geometry as BufferGeometry | undefined;
    if (!g) return;
    g.getAttribute('position').needsUpdate = true;
    g.getAttribute('normal').needsUpdate = true;
    this.invalidate();
  }

  private frameCamera(bs: Sphere): void {
    const c = bs.center, r = bs.radius;
    this.camera.near = r / 100;
    this.camera.far = r * 100;
    this.camera.position.set(c.x + 1.6 * r, c.y - 2.4 * r, c.z + 1.3 * r);
    this.controls.target.copy(c);
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  setMode(m: Mode): void {
    if (m !== this.mode) this.handlers[this.mode].exit();
    this.mode = m;
    this.panel.setMode(m);
    const lacks = m === 'poke' ? (!this.solver ? 'no deformation in this model' : 'poke: drag the surface')
      : m === 'rub' ? (!this.texture ? 'no contact texture in this model' + (this.gainField ? ' (scraping sound only)' : '') : 'rub: drag along the surface')
      : (!this.gainField ? 'no sound in this model' : 'tap: click the surface');
    this.panel.readout.textContent = lacks;
    this.invalidate();
  }

  setOverlay(o: Overlay): void {
    if (!this.overlays || !this.mesh || !this.geometry) return;
    const info = this.overlays.info.get(o);
    if (!info?.available) o = 'surface';
    this.overlay = o;
    const colors = this.overlays.colors.get(o)!;
    const attr = this.geometry.getAttribute('color') as BufferAttribute;
    (attr.array as Float32Array).set(colors);    // model vertex colours into display k < V_L …
    this.spreadToCopies(attr.array as Float32Array);   // … and each seam copy from its vertex
    attr.needsUpdate = true;
    const textured = o === 'surface' && (this.originalMaterial as MeshStandardMaterial | null)?.map;
    this.mesh.material = textured ? this.originalMaterial! : this.vertexMaterial;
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
    this.display?.showColors(colors, o === 'surface', this.vertexMaterial);
    this.panel.setOverlayInfo(this.overlays.info, o);
    this.invalidate();
  }

  rayAt(clientX: number, clientY: number): Ray {
    const r = this.canvas.getBoundingClientRect();
    this.ndc.set(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(this.ndc, this.camera);
    return this.raycaster.ray;
  }

  /** Surface point under the pointer into `out` (face ids are model vertex ids); false on a miss. */
  pick(clientX: number, clientY: number, out: SurfaceHit): boolean {
    if (!this.mesh) return false;
    this.rayAt(clientX, clientY);
    if (this.display) return this.display.pick(this.raycaster, out);
    this.hitList.length = 0;
    this.raycaster.intersectObject(this.mesh, false, this.hitList as never);
    const h = this.hitList[0];
    if (!h || !h.face || !h.barycoord) return false;
    out.x = h.point.x; out.y = h.point.y; out.z = h.point.z;
    const map = this.toModel;   // display vertex → model vertex (texture seams)
    out.i0 = map[h.face.a]; out.i1 = map[h.face.b]; out.i2 = map[h.face.c];
    out.b0 = h.barycoord.x; out.b1 = h.barycoord.y; out.b2 = h.barycoord.z;
    return true;
  }

  private readonly downHit: SurfaceHit = { x: 0, y: 0, z: 0, i0: 0, i1: 0, i2: 0, b0: 1, b1: 0, b2: 0 };

  private pointerDown(e: PointerEvent): void {
    if (e.button !== 0 || !this.pick(e.clientX, e.clientY, this.downHit)) return;
    this.capturing = this.handlers[this.mode].down(this.downHit, e);
    if (this.capturing) this.controls.enabled = false;
  }

  private pointerUp(e: PointerEvent): void {
    if (!this.capturing) return;
    this.capturing = false;
    this.controls.enabled = true;
    this.handlers[this.mode].up(e);
  }

  /** Index of the free vertex (deformation level) nearest to a point. */
  nearestFreeVertex(x: number, y: number, z: number): number {
    const d = this.model!.deformation!;
    let best = 0, bd = Infinity;
    for (let j = 0; j < d.freeCount; j++) {
      const v = 3 * d.freeIds[j];
      const dx = this.rest[v] - x, dy = this.rest[v + 1] - y, dz = this.rest[v + 2] - z;
      const q = dx * dx + dy * dy + dz * dz;
      if (q < bd) { bd = q; best = j; }
    }
    return best;
  }

  /** Deform the display mesh by free-vertex displacements (3n,); returns max |u| (m). */
  showDeformation(uFree: Float64Array): number {
    const field = this.field!;
    field.prolong(uFree);
    const maxU = field.apply(this.rest, this.positions, 1, this.copiesShown ? Infinity : this.modelCount);
    this.updateNormals();
    this.display?.follow(field.u, this.normals);
    this.markMoved();
    return maxU;
  }

  restoreRest(): void {
    if (!this.geometry) return;
    this.positions.set(this.rest);
    this.updateNormals();
    this.display?.restore();
    this.markMoved();
  }

  private readonly arrowDir = new Vector3();

  /** Force arrow at a point (m) along (fx, fy, fz), length ∝ |f| (0.1 diameter per newton, capped). */
  showArrow(x: number, y: number, z: number, fx: number, fy: number, fz: number, mag: number): void {
    this.invalidate();
    if (!(mag > 0)) { this.arrow.visible = false; return; }
    const len = Math.min(0.1 * this.diameter * mag, 0.6 * this.diameter);
    this.arrowDir.set(fx / mag, fy / mag, fz / mag);
    this.arrow.position.set(x - this.arrowDir.x * len, y - this.arrowDir.y * len, z - this.arrowDir.z * len);
    this.arrow.setDirection(this.arrowDir);
    this.arrow.setLength(len, 0.25 * len, 0.12 * len);
    this.arrow.visible = true;
  }

  /** True when the readout may be rewritten (ten times a second), so callers skip building text. */
  readoutDue(): boolean {
    return performance.now() - this.readoutAt > 100;
  }

  /** Live readout, written at most ten times a second. */
  readoutText(text: string): void {
    this.pendingReadout = text;
    this.wake();
  }

  /** Time (ms) the last frame's own work took: mode update, deformation and render. */
  lastWorkMs = 0;

  /**
   * One animation frame: the mode's update (a poke deforms here), the render if anything
   * changed, the readout (≤ 10 Hz) and the spectrum (≤ 30 Hz, only while something sounds).
   * When nothing changed and nothing is pending the loop stops until the next `invalidate`.
   */
  private frame(now: number): void {
    if (this.onFrame) this.onFrame(now);   // a scripted driver (the benchmark) moves things first
    const w0 = performance.now();
    const busy = this.handlers[this.mode].frame(now);
    const drawn = this.needsRender;
    if (drawn) {
      this.needsRender = false;
      this.renderer.render(this.scene, this.camera);
      this.renders++;
    }
    this.lastWorkMs = performance.now() - w0;
    if (this.pendingReadout && now - this.readoutAt > 100) {
      this.panel.readout.textContent = this.pendingReadout;
      this.pendingReadout = '';
      this.readoutAt = now;
    }
    const sounding = this.spectrum.draw(this.audio.analyser, now);
    if (drawn) this.fps.tick(now);
    if (!busy && !sounding && !this.needsRender && !this.pendingReadout && !this.onFrame) {
      this.looping = false;
      this.renderer.setAnimationLoop(null);
      this.fps.pause();
    }
  }
}
