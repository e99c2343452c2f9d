import { ImpactPulse } from '../audio/ImpactPulse';
import type { Viewer } from '../Viewer';
import type { ModeHandler, SurfaceHit } from './Mode';

/** Striker assumed by the viewer: a 10 g mallet, restitution 0.5, 0.5 ms contact. */
export const STRIKER = { massKg: 0.01, restitution: 0.5, contactTimeS: 5e-4 };

/**
 * tap: a click plays the impact sound at the hit point — complex gains (amplitude and phase,
 * ContactGains) interpolated over the hit triangle (barycentric), impulse J = (1 + e)·m·v from the chosen impact speed, a
 * raised-cosine force pulse of the striker's contact time (physcan/sound/pulse.py).
 */
export class TapMode implements ModeHandler {
  readonly mode = 'tap' as const;

  constructor(private readonly v: Viewer) {}

  down(hit: SurfaceHit): boolean {
    const v = this.v;
    v.marker.position.set(hit.x, hit.y, hit.z);
    v.marker.scale.setScalar(0.012 * v.diameter);
    v.marker.visible = true;
    if (!v.contactGains) {
      v.panel.readout.textContent = 'no sound in this model';
      return false;
    }
    const speed = Number(v.panel.speedInput.value);
    const J = ImpactPulse.impulseOf(STRIKER.massKg, speed, STRIKER.restitution);
    const gains = v.contactGains.at(hit.i0, hit.i1, hit.i2, hit.b0, hit.b1, hit.b2);
    v.audio.start().then(() => { v.audio.strike(gains, STRIKER.contactTimeS, J); v.soundStarted(); });
    v.panel.readout.textContent = `tap at vertex ${hit.b0 >= hit.b1 && hit.b0 >= hit.b2 ? hit.i0 : hit.b1 >= hit.b2 ? hit.i1 : hit.i2}: `
      + `${speed.toFixed(2)} m/s, impulse ${(J * 1e3).toFixed(1)} mN·s`;
    return false;
  }

  move(): void {}
  up(): void {}
  frame(): boolean { return false; }
  exit(): void { this.v.marker.visible = false; }
}
