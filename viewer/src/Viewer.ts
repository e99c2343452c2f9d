import {
  AmbientLight, ArrowHelper, BufferGeometry, Color, DirectionalLight, Mesh, MeshStandardMaterial,
  Object3D, PerspectiveCamera, Ray, Raycaster, Scene, SphereGeometry, Sphere, Vector2, Vector3, WebGLRenderer,
  MeshBasicMaterial, MeshLambertMaterial, Material,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { AudioEngine } from './audio/AudioEngine';
import { BehaviorData } from './model/BehaviorData';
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
import type { DisplaySurface } from './render/DisplaySurface';
import { ModelSurface } from './render/ModelSurface';

/** Seed of the live rub's noise (the tests pass their own noise stream). */
export const RUB_SEED = 1;

/**
 * The viewer: a three.js scene with one physcan model, the three modes, overlays, panel,
 * audio and frame-rate meter. The frame loop (`frame`) allocates nothing: deformation goes
 * through preallocated solver and field arrays into the existing position/normal buffers.
 * The model's surface — the drawn mesh, its texture-seam map, positions, normals and a
 * format-1.4 model's display surface — is `render/ModelSurface.ts`; this class wires it to
 * the scene, the camera, the pointer, the modes and the physics.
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
  /** The model's surface: mesh, seam map, positions, normals, display surface (render/ModelSurface.ts). */
  surface: ModelSurface | null = null;
  diameter = 1;
  overlays: OverlayColors | null = null;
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
  private readonly raycaster = new Raycaster();
  private readonly ndc = new Vector2();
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

  /** The model surface's parts, for the modes and the tests (null/empty before a model is loaded). */
  get mesh(): Mesh | null { return this.surface?.mesh ?? null; }
  get geometry(): BufferGeometry | null { return this.surface?.geometry ?? null; }
  get vertexGeometry(): BufferGeometry | null { return this.surface?.vertexGeometry ?? null; }
  get display(): DisplaySurface | null { return this.surface?.display ?? null; }
  get rest(): Float32Array { return this.surface?.rest ?? Viewer.NONE; }
  get positions(): Float32Array { return this.surface?.positions ?? Viewer.NONE; }
  get modelCount(): number { return this.surface?.modelCount ?? 0; }
  get toModel(): Uint32Array<ArrayBufferLike> { return this.surface?.toModel ?? new Uint32Array(0); }
  private static readonly NONE = new Float32Array(0);

  private install(found: Mesh, loaded: BehaviorData, name: string): void {
    this.handlers[this.mode].exit();
    const surface = new ModelSurface(found, loaded, name);
    if (this.surface) this.scene.remove(this.surface.drawn);
    this.surface?.dispose();
    this.surface = surface;
    const model = surface.model, V = surface.modelCount;
    this.model = model;
    this.fileName = name;
    this.scene.add(surface.drawn);
    const bs = surface.boundingSphere;
    this.diameter = 2 * bs.radius;
    this.marker.scale.setScalar(0.012 * this.diameter);
    this.frameCamera(bs);
    const g = new VertexGraph(surface.modelFaces, V);
    this.gainField = model.sound && model.sound.vertexCount > 0 ? new GainField(model.sound, g) : null;
    this.contactGains = this.gainField ? new ContactGains(model.sound!, this.gainField, this.usePhases) : null;
    this.solver = model.deformation && model.mesh && model.deformation.freeCount > 0 ? new ContactSolver(model.deformation, model.mesh!) : null;
    this.field = this.solver ? new DisplacementField(model.mesh!, model.deformation!) : null;
    this.textureRows = model.contactTexture ? g.nearestSource(model.contactTexture.vertexIds) : new Int32Array(0);
    this.texture = model.contactTexture && model.contactTexture.vertexIds.length > 0
      ? new TextureRenderer(model.contactTexture, new RngNoise(RUB_SEED), this.textureRows) : null;
    this.overlays = new OverlayColors(model, surface.modelFaces, V, surface.baseColors);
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
    if (!this.overlays || !this.surface) return;
    const info = this.overlays.info.get(o);
    if (!info?.available) o = 'surface';
    this.overlay = o;
    this.surface.showColors(this.overlays.colors.get(o)!, o === 'surface', this.vertexMaterial);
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
    if (!this.surface) return false;
    this.rayAt(clientX, clientY);
    return this.surface.pick(this.raycaster, out);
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
    const maxU = this.surface!.deform(field);
    this.invalidate();
    return maxU;
  }

  restoreRest(): void {
    if (!this.surface) return;
    this.surface.restore();
    this.invalidate();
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
