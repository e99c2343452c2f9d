/**
 * Frame-rate meter: intervals between drawn frames in a preallocated ring, shown as frames
 * per second (mean over the last `window` frames). The viewer renders on demand, so `pause`
 * marks the end of a run of frames (the idle gap is not counted) and the meter says "idle".
 * `tick` allocates nothing.
 */
export class FpsMeter {
  readonly intervals: Float64Array;
  private head = 0;
  private filled = 0;
  private last = -1;
  private shownAt = 0;
  fps = 0;
  frames = 0;

  constructor(private readonly el: HTMLElement | null, readonly window = 120) {
    this.intervals = new Float64Array(window);
  }

  tick(now: number): void {
    if (this.last >= 0) {
      this.intervals[this.head] = now - this.last;
      this.head = (this.head + 1) % this.window;
      if (this.filled < this.window) this.filled++;
    }
    this.last = now;
    this.frames++;
    if (now - this.shownAt > 500 && this.filled > 0) {
      let s = 0;
      for (let i = 0; i < this.filled; i++) s += this.intervals[i];
      this.fps = (1000 * this.filled) / s;
      if (this.el) this.el.textContent = `${this.fps.toFixed(0)} fps`;
      this.shownAt = now;
    }
  }

  /** No frames until the next `tick`: the gap is not an interval. */
  pause(): void {
    this.last = -1;
    if (this.el) this.el.textContent = this.fps > 0 ? `idle (last ${this.fps.toFixed(0)} fps)` : 'idle';
    this.shownAt = 0;
  }

  reset(): void {
    this.head = 0;
    this.filled = 0;
    this.last = -1;
    this.frames = 0;
  }
}
