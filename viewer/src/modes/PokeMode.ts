import type { Viewer } from '../Viewer';
import type { ModeHandler, SurfaceHit } from './Mode';

/**
 * poke: dragging pushes a spherical probe (the contact solver's pressure mask) into the
 * surface along the inward normal at the grabbed point — deeper the farther the pointer
 * moves, up to 15 % of the object's diameter (the linear model's range, paper §5). The
 * contact solver gives every vertex's displacement and the force, shown as an arrow and in
 * newtons with the largest displacement in millimetres.
 */
export class PokeMode implements ModeHandler {
  readonly mode = 'poke' as const;
  /** Free vertex grabbed (−1: none). */
  contact = -1;
  /** Probe centre (m) when touching, the inward direction, and the push depth (m). */
  readonly touch = new Float64Array(3);
  readonly inward = new Float64Array(3);
  depth = 0;
  /** Solver steps per frame (the active set changes by ≤ 8 vertices per step). */
  stepsPerFrame = 3;
  private dirty = false;
  private downX = 0;
  private downY = 0;

  constructor(private readonly v: Viewer) {}

  down(hit: SurfaceHit, e: PointerEvent): boolean {
    const v = this.v;
    if (!v.solver) {
      v.panel.readout.textContent = 'no deformation in this model';
      return false;
    }
    this.grab(v.nearestFreeVertex(hit.x, hit.y, hit.z));
    this.downX = e.clientX;
    this.downY = e.clientY;
    return true;
  }

  /** Put the probe on free vertex `j`, touching (depth 0). */
  grab(j: number): void {
    const s = this.v.solver!;
    this.contact = j;
    for (let c = 0; c < 3; c++) {
      this.inward[c] = -s.N[3 * j + c];
      this.touch[c] = s.X[3 * j + c] + s.radius * s.N[3 * j + c];
    }
    s.clear();
    this.depth = 0;
    this.dirty = true;
    this.v.wake();
  }

  /** Push depth (m) along the inward normal (scripted pokes, the benchmark). */
  push(depth: number): void {
    this.depth = Math.min(Math.max(depth, 0), 0.15 * this.v.diameter);
    this.dirty = true;
    this.v.wake();
  }

  move(e: PointerEvent): void {
    if (this.contact < 0) return;
    const px = Math.hypot(e.clientX - this.downX, e.clientY - this.downY);
    this.push((px / Math.max(this.v.canvas.clientHeight, 1)) * 0.5 * this.v.diameter);
  }

  up(): void {
    this.release();
  }

  release(): void {
    if (this.contact < 0) return;
    this.contact = -1;
    this.v.solver?.clear();
    this.v.restoreRest();
    this.v.arrow.visible = false;
    this.v.marker.visible = false;
    this.v.readoutText('poke: drag the surface');
  }

  frame(): boolean {
    if (!this.dirty || this.contact < 0) return false;
    this.dirty = false;
    const v = this.v, s = v.solver!;
    const d = this.depth;
    const x = this.touch[0] + d * this.inward[0], y = this.touch[1] + d * this.inward[1], z = this.touch[2] + d * this.inward[2];
    for (let k = 1; k < this.stepsPerFrame; k++) s.step(x, y, z, false);
    const f = s.step(x, y, z, true);
    const maxU = v.showDeformation(s.u);
    const fmag = Math.sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    // the arrow ends where the probe touches and shows the force it applies to the object
    const r = s.radius;
    v.showArrow(x + r * this.inward[0], y + r * this.inward[1], z + r * this.inward[2], -f[0], -f[1], -f[2], fmag);
    v.marker.position.set(x, y, z);
    v.marker.scale.setScalar(r);
    v.marker.visible = true;
    if (v.readoutDue()) v.readoutText(`poke: force ${fmag.toFixed(3)} N, max displacement ${(maxU * 1e3).toFixed(2)} mm, ${s.s} contacts`);
    return false;
  }

  exit(): void {
    this.release();
  }
}
