import { ModalSynth } from '../audio/ModalSynth';
import { PROCESSOR_NAME, ScrapeScript, SynthOptions } from '../audio/SynthMessages';

/**
 * The modal synthesizer with a scripted scrape (`processorOptions.scrapeScript`), for the
 * browser tests' offline comparison with physcan.sound.render.render_scrape_wav. Built as
 * its own worklet module (test-synth-processor.js), loaded only by the test API (`?test=1`).
 */
class ScriptedSynth extends ModalSynth {
  private readonly script: ScrapeScript | null;
  private nextBlock = 0;

  constructor(options: AudioWorkletNodeOptions) {
    super(options);
    this.script = ((options.processorOptions ?? {}) as SynthOptions).scrapeScript ?? null;
  }

  /** The scripted scrape's excitation for this quantum (blocks start on quantum boundaries). */
  protected override addScrape(B: number): void {
    if (!this.script) return super.addScrape(B);
    const sc = this.script, ex = this.scrape, N = this.bank.modeCount, P = sc.order;
    while (this.nextBlock < sc.starts.length && sc.starts[this.nextBlock] <= this.frame) {
      const b = this.nextBlock++;
      this.bank.setGains(sc.gains.subarray(b * N, (b + 1) * N),
        sc.gainsIm.length ? sc.gainsIm.subarray(b * N, (b + 1) * N) : null);
      ex.setTexture(sc.a.subarray(b * P, (b + 1) * P), P, sc.mu[b], sc.sigma[b], sc.step);
      ex.force = sc.force;
    }
    const n = Math.max(0, Math.min(B, sc.speeds.length - this.frame));
    if (n > 0 && ex.block(this.scr, n, sampleRate, sc.speeds, this.frame)) for (let k = 0; k < n; k++) this.exc[k] += this.scr[k];
  }
}

registerProcessor(PROCESSOR_NAME, ScriptedSynth);
