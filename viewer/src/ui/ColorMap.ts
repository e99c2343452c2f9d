/** A perceptually ordered colour ramp (viridis, five stops, linear in between). */
export class ColorMap {
  private static readonly STOPS = [
    [0.267, 0.005, 0.329], [0.229, 0.322, 0.546], [0.128, 0.567, 0.551], [0.369, 0.789, 0.383], [0.993, 0.906, 0.144],
  ];

  /** Write the colour of t ∈ [0, 1] into out[o … o+2]. */
  static write(t: number, out: Float32Array, o: number): void {
    const s = ColorMap.STOPS;
    const x = Math.min(Math.max(Number.isFinite(t) ? t : 0, 0), 1) * (s.length - 1);
    const i = Math.min(Math.floor(x), s.length - 2);
    const f = x - i;
    for (let c = 0; c < 3; c++) out[o + c] = s[i][c] + f * (s[i + 1][c] - s[i][c]);
  }
}
