import { ImpactPulse } from './ImpactPulse';
import { ModalBank } from './ModalBank';
import { ScrapeExciter } from './ScrapeExciter';
import { MAX_MODES, SynthMessage, SynthOptions } from './SynthMessages';

export const BLOCK = 128;

/**
 * AudioWorklet modal synthesizer: one {@link ModalBank} driven by impact pulses and the
 * scraping exciter. The model arrives in `processorOptions` (or a 'model' message), strikes
 * and scrape updates through `port.postMessage`; messages are copied into preallocated
 * storage, and `process` (128-frame blocks) allocates nothing and never throws.
 * Registered by ModalSynthProcessor.ts (what the viewer ships); the browser tests' scripted
 * scrape is a subclass in its own bundle (testing/ScriptedSynthProcessor.ts).
 */
export class ModalSynth extends AudioWorkletProcessor {
  protected readonly bank = new ModalBank(MAX_MODES);
  private readonly pulse = new ImpactPulse(8192);
  private pulsePos = 0;
  protected readonly scrape: ScrapeExciter;
  protected readonly exc = new Float64Array(BLOCK);
  protected readonly scr = new Float64Array(BLOCK);
  private scale = 1;
  /** Samples rendered so far. */
  protected frame = 0;

  constructor(options: AudioWorkletNodeOptions) {
    super(options);
    const opts = (options.processorOptions ?? {}) as SynthOptions;
    this.scrape = new ScrapeExciter(opts.seed ?? 1);
    if (opts.scale !== undefined) this.scale = opts.scale;
    if (opts.model) this.handle(opts.model);
    if (opts.strike) this.handle(opts.strike);
    this.port.onmessage = (e: MessageEvent<SynthMessage>) => this.handle(e.data);
  }

  private handle(m: SynthMessage): void {
    switch (m.type) {
      case 'model':
        this.bank.setModes(m.frequencies, m.decayRates, sampleRate);
        this.pulse.length = 0;
        break;
      case 'strike':
        this.bank.setGains(m.gains, m.gainsIm);
        this.pulse.set(m.widthS, m.impulseNs, sampleRate);
        this.pulsePos = 0;
        break;
      case 'scrape':
        if (m.gains) this.bank.setGains(m.gains, m.gainsIm);
        this.scrape.speed = m.speed;
        this.scrape.force = m.force;
        this.scrape.setTexture(m.a, m.order, m.mu, m.sigma, m.step);
        if (!(m.force > 0)) this.scrape.muE = NaN;
        // outside process(): the reply may allocate. An exciter not sounding yet (μ_e NaN: no
        // block rendered since the contact began, e.g. after a pause of the pointer stopped the
        // scrape) has nothing to report, so the readout keeps the last μ_e heard.
        if (m.report && Number.isFinite(this.scrape.muE)) this.port.postMessage({ type: 'muE', muE: this.scrape.muE, mu: this.scrape.mu });
        break;
      case 'scale':
        this.scale = m.value;
        break;
    }
  }

  /** Add this quantum's scraping excitation (N·s per sample) to `exc`: the live scrape. */
  protected addScrape(B: number): void {
    if (this.scrape.block(this.scr, B, sampleRate)) for (let k = 0; k < B; k++) this.exc[k] += this.scr[k];
  }

  process(_inputs: Float32Array[][], outputs: Float32Array[][]): boolean {
    const channels = outputs[0];
    if (!channels || channels.length === 0) return true;
    const out = channels[0];
    const B = Math.min(out.length, BLOCK);
    const exc = this.exc;
    const p = this.pulse;
    for (let k = 0; k < B; k++) exc[k] = this.pulsePos < p.length ? p.samples[this.pulsePos++] : 0;
    this.addScrape(B);
    this.bank.block(exc, out, this.scale);
    for (let c = 1; c < channels.length; c++) channels[c].set(out);
    this.frame += B;
    return true;
  }
}
