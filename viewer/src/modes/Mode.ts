/** The three interaction modes; the current one is always shown in the panel. */
export type Mode = 'tap' | 'poke' | 'rub';

/** A surface point under the pointer: model vertex ids of the hit face (display ids mapped through `Viewer.toModel`) and barycentric weights. */
export interface SurfaceHit {
  x: number; y: number; z: number;
  i0: number; i1: number; i2: number;
  b0: number; b1: number; b2: number;
}

/** What every mode handles; the viewer routes pointer events and frames to the active one. */
export interface ModeHandler {
  readonly mode: Mode;
  /** Pointer pressed on the surface; return true to capture the drag (orbit is paused). */
  down(hit: SurfaceHit, e: PointerEvent): boolean;
  move(e: PointerEvent): void;
  up(e: PointerEvent): void;
  /** Once per animation frame (no allocation); true while the mode needs further frames
   * (render on demand: the viewer's loop stops when no mode, overlay or sound needs one). */
  frame(now: number): boolean;
  /** Leaving this mode. */
  exit(): void;
}
