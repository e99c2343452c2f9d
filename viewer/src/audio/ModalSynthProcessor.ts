import { ImpactPulse } from './ImpactPulse';
import { ModalBank } from './ModalBank';
import { ScrapeExciter } from './ScrapeExciter';
import { MAX_MODES, PROCESSOR_NAME, ScrapeScript, SynthMessage, SynthOptions } from './SynthMessages';

const BLOCK = 128;

/**
 * AudioWorklet modal synthesizer: one {@link ModalBank} driven by impact pulses and the
 * scraping exciter. The model arrives in `processorOptions` (or a 'model' message), strikes
 * and scrape updates through `port.postMessage`; messages are copied into preallocated
 * storage, and `process` (128-frame blocks) allocates nothing and never throws.
 */
class ModalSynthProcessor extends AudioWorkletProcessor {
  private readonly bank = new ModalBank(MAX_MODES);
  private readonly pulse = new ImpactPulse(8192);
  private pulsePos = 0;
  private readonly scrape: ScrapeExciter;
  private readonly exc = new Float64Array(BLOCK);
  private readonly scr = new Float64Array(BLOCK);
  private scale = 1;
  /** Samples rendered so far; the scripted scrape (offline tests) and its next block. */
  private frame = 0;
  private script: ScrapeScript | null = null;
  private nextBlock = 0;

  constructor(options: AudioWorkletNodeOptions) {
    super(options);
    const opts = (options.processorOptions ?? {}) as SynthOptions;
    this.scrape = new ScrapeExciter(opts.seed ?? 1);
    if (opts.scale !== undefined) this.scale = opts.scale;
    if (opts.model) this.handle(opts.model);
    if (opts.strike) this.handle(opts.strike);
    if (opts.scrapeScript) this.script = opts.scrapeScript;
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
        // outside process(): the reply may allocate
        if (m.report) this.port.postMessage({ type: 'muE', muE: this.scrape.muE, mu: this.scrape.mu });
        break;
      case 'scale':
        this.scale = m.value;
        break;
    }
  }

  process(_inputs: Float32Array[][], outputs: Float32Array[][]): boolean {
    const channels = outputs[0];
    if (!channels || channels.length === 0) return true;
    const out = channels[0];
    const B = Math.min(out.length, BLOCK);
    const exc = this.exc;
    const p = this.pulse;
    for (let k = 0; k < B; k++) exc[k] = this.pulsePos < p.length ? p.samples[this.pulsePos++] : 0;
    if (this.script) this.scripted(B);
    else if (this.scrape.block(this.scr, B, sampleRate)) for (let k = 0; k < B; k++) exc[k] += this.scr[k];
    this.bank.block(exc, out, this.scale);
    for (let c = 1; c < channels.length; c++) channels[c].set(out);
    this.frame += B;
    return true;
  }

  /** The scripted scrape's excitation for this quantum into `exc` (blocks start on quantum boundaries). */
  private scripted(B: number): void {
    const sc = this.script!, ex = this.scrape, N = this.bank.modeCount, P = sc.order;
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

registerProcessor(PROCESSOR_NAME, ModalSynthProcessor);
