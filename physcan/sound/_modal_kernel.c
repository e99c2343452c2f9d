/* Modal synthesis kernel: a bank of complex one-pole resonators (paper §7 "Rendering").
 *
 *   z_n[k] = p_n z_n[k-1] + a_n x[k],   out[k] = sum_n Im z_n[k]
 *
 * The pole is passed as q = p - 1 (float32, computed in float64 by the caller) and applied
 * as z + q z with fused multiply-adds, so the effective pole 1 + q keeps the precision of
 * q: a 60 Hz mode's pole is exact to ~5e-10 instead of float32's 6e-8 (FIELD-NOTES:
 * resonator precision). The remaining error of the float32 q would still grow linearly
 * with time (n samples × ~6e-8 per mode at high frequencies), so at every chunk end the state
 * is multiplied by 1 + CH·e, e = log(p / (1 + fl(q))) computed in float64 by the caller,
 * every CH samples counted from the bank's start (the count lives in the caller's state,
 * so the result does not depend on how a signal is cut into calls, and the correction is
 * never below float32 resolution): the pole's drift is cancelled to first order and the
 * error stays bounded by ~CH × 6e-8.
 *
 * Layout: z (state) and a (gains) are interleaved complex64 (numpy's layout, so the Python
 * state stays the truth); q is structure-of-arrays. Modes are processed in tiles of
 * TILE = NV vectors (GCC/Clang vector extensions, width chosen by -march), samples in
 * chunks of CH: each tile's state stays in registers for a chunk, and per-lane partial
 * sums go to a stack accumulator that is reduced once per sample per chunk.
 *
 * Denormal safety: flush-to-zero is switched on for the duration of a call (x86 MXCSR,
 * aarch64 FPCR; restored on return), and every CH samples modes with
 * |z| < gate are set to exactly zero, as the numpy path does. A tile whose state is all
 * zero and that receives no input in a chunk is skipped. No heap allocation.
 */
#include <stddef.h>
#include <string.h>
#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define HAVE_MXCSR 1
#endif

#if defined(__AVX512F__)
#define VB 64
#elif defined(__AVX__)
#define VB 32
#else
#define VB 16
#endif
typedef float vf __attribute__((vector_size(VB)));
#define L (VB / 4)
#define NV 4
#define TILE (NV * L)
#define CH 256

int modal_tile(void) { return TILE; }

static inline vf ld(const float *p) { vf v; memcpy(&v, p, sizeof v); return v; }
static inline void st(float *p, vf v) { memcpy(p, &v, sizeof v); }

static unsigned fz_on(void) {
#if defined(HAVE_MXCSR)
    unsigned old = _mm_getcsr();
    _mm_setcsr(old | 0x8040);            /* FTZ | DAZ */
    return old;
#elif defined(__aarch64__)
    unsigned long old;
    __asm__ volatile("mrs %0, fpcr" : "=r"(old));
    __asm__ volatile("msr fpcr, %0" : : "r"(old | (1UL << 24)));
    return (unsigned)old;
#else
    return 0;
#endif
}

static void fz_off(unsigned old) {
#if defined(HAVE_MXCSR)
    _mm_setcsr(old);
#elif defined(__aarch64__)
    unsigned long o = old;
    __asm__ volatile("msr fpcr, %0" : : "r"(o));
#else
    (void)old;
#endif
}

/* One tile over one chunk of ns samples. zr/zi/qr/qi/ar/ai: TILE floats (local copies). */
static void tile_chunk(int ns, const float *qr, const float *qi, const float *er,
                       const float *ei, const float *ar, const float *ai, float *zr, float *zi,
                       const float *x, vf *acc, int correct) {
    vf r[NV], i[NV], QR[NV], QI[NV];
    for (int v = 0; v < NV; v++) {
        r[v] = ld(zr + v * L); i[v] = ld(zi + v * L);
        QR[v] = ld(qr + v * L); QI[v] = ld(qi + v * L);
    }
    if (x) {
        vf AR[NV], AI[NV];
        for (int v = 0; v < NV; v++) { AR[v] = ld(ar + v * L); AI[v] = ld(ai + v * L); }
        for (int k = 0; k < ns; k++) {
            vf s = {0}, xk = (vf){0} + x[k];
            for (int v = 0; v < NV; v++) {
                vf nr = r[v] + QR[v] * r[v] - QI[v] * i[v] + AR[v] * xk;
                vf ni = i[v] + QR[v] * i[v] + QI[v] * r[v] + AI[v] * xk;
                r[v] = nr; i[v] = ni; s += ni;
            }
            acc[k] += s;
        }
    } else {
        for (int k = 0; k < ns; k++) {
            vf s = {0};
            for (int v = 0; v < NV; v++) {
                vf nr = r[v] + QR[v] * r[v] - QI[v] * i[v];
                vf ni = i[v] + QR[v] * i[v] + QI[v] * r[v];
                r[v] = nr; i[v] = ni; s += ni;
            }
            acc[k] += s;
        }
    }
    if (!correct) {
        for (int v = 0; v < NV; v++) { st(zr + v * L, r[v]); st(zi + v * L, i[v]); }
        return;
    }
    vf fn = (vf){0} + (float)CH;
    for (int v = 0; v < NV; v++) {
        vf ER = ld(er + v * L) * fn, EI = ld(ei + v * L) * fn;
        vf nr = r[v] + ER * r[v] - EI * i[v];
        vf ni = i[v] + ER * i[v] + EI * r[v];
        st(zr + v * L, nr); st(zi + v * L, ni);
    }
}

/* Advance n_modes resonators by n_samples; out[k] = sum_n Im z_n[k] (overwritten).
 * q_re, q_im, e_re, e_im: (n_modes rounded up to a multiple of modal_tile()) floats,
 * zero-padded: q = p - 1, e = log(p / (1 + q)) (the drift correction, per sample);
 * a, z: (n_modes,) interleaved complex64; x: (n_samples,) or NULL for no input;
 * phase: samples since the bank started, mod CH (updated);
 * gate: modes with |z| < gate every CH samples are set to zero. */
void modal_block(int n_modes, int n_samples, const float *q_re, const float *q_im,
                 const float *e_re, const float *e_im, const float *a, float *z,
                 const float *x, float *out, int *phase, float gate) {
    unsigned csr = fz_on();
    float g2 = gate * gate;
    vf acc[CH];
    float zr[TILE], zi[TILE], ar[TILE], ai[TILE];
    for (int k0 = 0, ns; k0 < n_samples; k0 += ns) {
        int room = CH - *phase;
        ns = n_samples - k0 < room ? n_samples - k0 : room;
        *phase = (*phase + ns) % CH;
        int correct = *phase == 0;
        const float *xc = NULL;
        if (x)
            for (int k = 0; k < ns; k++)
                if (x[k0 + k] != 0.0f) { xc = x + k0; break; }
        memset(acc, 0, sizeof(vf) * (size_t)ns);
        for (int t0 = 0; t0 < n_modes; t0 += TILE) {
            int nt = n_modes - t0 < TILE ? n_modes - t0 : TILE;
            float *zt = z + 2 * (size_t)t0;
            const float *at = a + 2 * (size_t)t0;
            int live = 0, drive = 0;
            for (int m = 0; m < nt; m++) {
                zr[m] = zt[2 * m]; zi[m] = zt[2 * m + 1];
                live |= (zr[m] != 0.0f) | (zi[m] != 0.0f);
            }
            if (xc)
                for (int m = 0; m < nt; m++) {
                    ar[m] = at[2 * m]; ai[m] = at[2 * m + 1];
                    drive |= (ar[m] != 0.0f) | (ai[m] != 0.0f);
                }
            if (!live && !drive) continue;
            for (int m = nt; m < TILE; m++) zr[m] = zi[m] = ar[m] = ai[m] = 0.0f;
            tile_chunk(ns, q_re + t0, q_im + t0, e_re + t0, e_im + t0, ar, ai, zr, zi, drive ? xc : NULL, acc, correct);
            for (int m = 0; m < nt; m++) {
                float r = zr[m], i = zi[m];
                int dead = correct && r * r + i * i < g2;
                zt[2 * m] = dead ? 0.0f : r;
                zt[2 * m + 1] = dead ? 0.0f : i;
            }
        }
        for (int k = 0; k < ns; k++) {
            float s = 0.0f;
            for (int l = 0; l < L; l++) s += acc[k][l];
            out[k0 + k] = s;
        }
    }
    fz_off(csr);
}
