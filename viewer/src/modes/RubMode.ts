import type { Viewer } from '../Viewer';
import type { ModeHandler, SurfaceHit } from './Mode';

/**
 * rub: dragging slides a probe along the surface with the chosen normal force. μ_e comes
 * from the contact texture's AR process advanced by the distance travelled
 * (TextureRenderer, the port of physcan/contact_texture/render.py); the friction force
 * μ_e·|f_n| opposes the motion and is drawn as an arrow; the scraping sound's excitation
 * is advanced by distance too, so its pitch follows the speed.
 */
export class RubMode implements ModeHandler {
  readonly mode = 'rub' as const;
  private active = false;
  private readonly last = new Float64Array(3);
  private lastT = 0;
  private lastMoveT = 0;
  speed = 0;
  /** The μ_e last shown, where it came from ('sound': the worklet's scrape exciter), and how many were shown. */
  muE = 0;
  muESource: 'none' | 'texture' | 'sound' = 'none';
  shownMuE = 0;
  private fn = 0;
  private readonly dir = new Float64Array(3);
  private readonly at = new Float64Array(3);
  private readonly hit: SurfaceHit = { x: 0, y: 0, z: 0, i0: 0, i1: 0, i2: 0, b0: 1, b1: 0, b2: 0 };

  constructor(private readonly v: Viewer) {
    v.audio.onMuE = (muE, mu) => this.onSoundMuE(muE, mu);
  }

  down(hit: SurfaceHit, e: PointerEvent): boolean {
    if (!this.v.texture && !this.v.gainField) {
      this.v.panel.readout.textContent = 'no contact texture or sound in this model';
      return false;
    }
    this.active = true;
    Object.assign(this.hit, hit);
    this.last[0] = hit.x; this.last[1] = hit.y; this.last[2] = hit.z;
    this.lastT = e.timeStamp;
    this.lastMoveT = e.timeStamp;
    this.speed = 0;
    this.v.marker.position.set(hit.x, hit.y, hit.z);
    this.v.marker.scale.setScalar(0.012 * this.v.diameter);
    this.v.marker.visible = true;
    if (this.v.gainField) this.v.audio.start();
    this.slide(this.hit, 0, 0);
    return true;
  }

  move(e: PointerEvent): void {
    if (!this.active) return;
    if (!this.v.pick(e.clientX, e.clientY, this.hit)) return;
    const h = this.hit;
    const dx = h.x - this.last[0], dy = h.y - this.last[1], dz = h.z - this.last[2];
    const dist = Math.sqrt(dx * dx + dy * dy + dz * dz);
    const dt = Math.max((e.timeStamp - this.lastT) / 1000, 1e-3);
    this.speed = 0.7 * this.speed + 0.3 * (dist / dt);
    this.last[0] = h.x; this.last[1] = h.y; this.last[2] = h.z;
    this.lastT = e.timeStamp;
    this.lastMoveT = e.timeStamp;
    this.v.marker.position.set(h.x, h.y, h.z);
    this.slide(h, dist, dist > 0 ? 1 / dist : 0, dx, dy, dz);
  }

  /**
   * Advance the contact by `dist` m at `h`: readout, friction arrow and sound. One roughness
   * process: while the sound plays (a model with sound, audio running) μ_e is the scrape
   * exciter's, reported by the worklet (`onSoundMuE`), and the main thread only mixes the
   * contact triangle's models (TextureRenderer.contact) for it; without sound the main
   * thread's TextureRenderer advances by distance and is the one process.
   */
  slide(h: SurfaceHit, dist: number, inv: number, dx = 0, dy = 0, dz = 0): void {
    const v = this.v;
    const fn = Number(v.panel.forceInput.value);
    const tex = v.texture;
    if (inv > 0) { this.dir[0] = -dx * inv; this.dir[1] = -dy * inv; this.dir[2] = -dz * inv; }
    this.at[0] = h.x; this.at[1] = h.y; this.at[2] = h.z;
    this.fn = fn;
    const sounding = !!v.gainField && v.audio.running;
    if (v.gainField) {
      const g = v.contactGains!.at(h.i0, h.i1, h.i2, h.b0, h.b1, h.b2);
      if (tex) {
        if (sounding) tex.contact(h.i0, h.i1, h.i2, h.b0, h.b1, h.b2);
        v.audio.scrape(g, this.speed, fn, tex.a, tex.P, tex.mu, tex.sigma, tex.step, true);
      } else v.audio.scrape(g, this.speed, fn, v.flatAr, 0, 0.5, 0.05, 1e-4);   // white roughness about μ = 0.5
      v.soundStarted();
    }
    if (!tex) {
      v.readoutText(`rub: no contact texture in this model (sound only), speed ${(this.speed * 100).toFixed(1)} cm/s`);
      return;
    }
    if (sounding) {
      this.muESource = 'sound';
      return;   // μ_e arrives from the worklet (onSoundMuE)
    }
    this.muESource = 'texture';
    this.show(tex.stepTexture(h.i0, h.i1, h.i2, h.b0, h.b1, h.b2, dist), tex.mu, inv > 0);
  }

  /** μ_e reported by the worklet: the value driving the scraping sound now. */
  onSoundMuE(muE: number, mu: number): void {
    if (!this.active || !this.v.texture) return;
    this.show(muE, mu, this.speed > 0);
  }

  private show(muE: number, mu: number, arrow: boolean): void {
    const v = this.v;
    this.muE = muE;
    this.shownMuE++;
    const ff = muE * this.fn, d = this.dir;
    if (arrow) v.showArrow(this.at[0], this.at[1], this.at[2], d[0] * ff, d[1] * ff, d[2] * ff, ff);
    if (v.readoutDue()) v.readoutText(`rub: μ_e ${muE.toFixed(3)} (μ ${mu.toFixed(3)}), friction ${ff.toFixed(3)} N, `
      + `speed ${(this.speed * 100).toFixed(1)} cm/s`);
  }

  up(): void {
    this.stop();
  }

  private stop(): void {
    if (!this.active) return;
    this.active = false;
    this.speed = 0;
    this.v.arrow.visible = false;
    this.v.audio.scrape(null, 0, 0, this.v.flatAr, 0, 0, 0, 1e-4);
  }

  frame(now: number): boolean {
    // the probe has stopped moving: let the speed (and the scrape) decay
    if (this.active && now - this.lastMoveT > 120 && this.speed > 0) {
      this.speed = 0;
      if (this.v.gainField) this.v.audio.scrape(null, 0, 0, this.v.flatAr, 0, 0, 0, 1e-4);
    }
    return this.active && this.speed > 0;   // frames until the stop is noticed
  }

  exit(): void {
    this.stop();
    this.v.marker.visible = false;
  }
}
