/* Capacitance-matrix contact force step (James & Pai 1999, 2001), the compiled twin of
 * contact.py's step_contact / capacitance.py's add_contact / remove_contact: the same operations in the same order on the
 * same preallocated arrays (contact.ContactState), so the numpy path is its reference.
 *
 * Probe test of all n vertices (b = (X_i - q).n_i, disc = b^2 - |X_i - q|^2 + R^2, the normal
 * line meets the sphere for t in [tlo, thi] = -b -/+ sqrt(disc)); at most max_changes
 * single-vertex changes of the active set S (release the first vertex whose line misses the
 * sphere, else the arg-max of lambda if it is tensile, else add the most penetrating
 * unconstrained vertex), each a bordered update / downdate of C^-1 (O(|S|^2)); lambda = C^-1 t;
 * force = sum_k lambda_k NAS_k; optionally u = W[:, S] lambda. Ties break to the first index,
 * as numpy's argmin / argmax do. No allocation, no error paths.
 *
 * Only the candidates (disc > 0: the normal line meets the sphere; listed in ascending order
 * in cand) can penetrate: elsewhere sqrt(disc) is taken as 0, so tlo = thi and contact.py's
 * pen = z - tlo is <= 0 (or 0), never above eps. So z = Cn[:, S] lambda and pen are formed at the
 * candidates only — O(|cand| |S|) instead of O(n |S|) per change, the same choice and the
 * same arithmetic (pen and z hold stale values elsewhere; only disc, tlo, thi are complete).
 *
 * The active columns are read in place (Cn[:, S_k], CnR[:, S_k], W[:, S_k]) — the numpy
 * path's contiguous copies Gn, GnR, Gu (O(n) per change, the cost of a change at 5,000
 * vertices) are neither read nor kept up to date here.
 *
 * Names: ctx_t keeps the short names of the maths; kernel.py's _PTRS maps each to its field of
 * contact.ContactState (model / live / scratch): X0 centroid, P5 probe_test, A areas, N normals,
 * Cn compliance, CnR compliance_rows, W response; S active, in_S in_active, Cinv inverse,
 * lam traction, u displacement, Gn / GnR / Gu active_compliance / _rows / active_response,
 * NAS active_force (-A_i n_i per slot); tlo / thi line_near / line_far, z normal_move,
 * pen penetration, row gathered, cand candidates.
 *
 * Layouts (numpy): X0 (3); P5 (2n, 5) C-order; Cn, CnR (n, n) F-order; W (3n, n) F-order;
 * Gn, GnR (n, smax) F-order; Gu (3n, smax) F-order; Cinv (smax, smax) C-order; N (n, 3) and
 * NAS (smax, 3) C-order; S int64; in_S uint8 (numpy bool).
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

typedef struct {
    int64_t n, smax;
    const double *X0, *P5, *A, *N, *Cn, *CnR, *W;
    int64_t *S;
    uint8_t *in_S;
    double *Cinv, *lam, *target, *force, *u, *Gn, *GnR, *Gu, *NAS;
    double *disc, *tlo, *thi, *z, *pen, *w, *y, *row;
    int64_t *cand;
} ctx_t;

/* Bordered growth of C^-1 by vertex i; returns the new s (unchanged if skipped). */
static int64_t add(ctx_t *c, int64_t s, int64_t i, int *sat)
{
    const int64_t n = c->n, m = c->smax;
    double *Ci = c->Cinv, *w = c->w, *y = c->y;
    double sch;
    if (s >= m) { *sat = 1; return s; }
    if (s) {
        double d = 0.0;
        for (int64_t a = 0; a < s; a++) {           /* w = C^-1 b, b_k = C[S_k, i] */
            double acc = 0.0;
            for (int64_t b = 0; b < s; b++) acc += Ci[a * m + b] * c->CnR[i + c->S[b] * n];
            w[a] = acc;
        }
        for (int64_t b = 0; b < s; b++) y[b] = 0.0;  /* y = c^T C^-1, c_k = C[i, S_k] */
        for (int64_t a = 0; a < s; a++) {
            double ca = c->Cn[i + c->S[a] * n];
            for (int64_t b = 0; b < s; b++) y[b] += ca * Ci[a * m + b];
        }
        for (int64_t a = 0; a < s; a++) d += c->Cn[i + c->S[a] * n] * w[a];
        sch = c->Cn[i + i * n] - d;
    } else {
        sch = c->Cn[i + i * n];
    }
    if (!(sch > 0)) return s;                        /* dependent constraint: skip */
    if (s) {
        double ms = -1.0 / sch;
        for (int64_t a = 0; a < s; a++)
            for (int64_t b = 0; b < s; b++) Ci[a * m + b] += (w[a] * y[b]) / sch;
        for (int64_t a = 0; a < s; a++) Ci[a * m + s] = w[a] * ms;
        for (int64_t b = 0; b < s; b++) Ci[s * m + b] = y[b] * ms;
    }
    Ci[s * m + s] = 1.0 / sch;
    c->S[s] = i;
    for (int d = 0; d < 3; d++) c->NAS[3 * s + d] = c->N[3 * i + d] * -c->A[i];
    c->in_S[i] = 1;
    return s + 1;
}

/* Drop the k-th active vertex (rank-one downdate), move the last slot into k; new s. */
static int64_t rem(ctx_t *c, int64_t s, int64_t k)
{
    const int64_t n = c->n, m = c->smax, last = s - 1;
    double *Ci = c->Cinv, *e = c->w, *f = c->y;
    double g = Ci[k * m + k];
    if (last) {
        for (int64_t a = 0; a < s; a++) { e[a] = Ci[a * m + k]; f[a] = Ci[k * m + a]; }
        for (int64_t a = 0; a < s; a++)
            for (int64_t b = 0; b < s; b++) Ci[a * m + b] -= (e[a] * f[b]) / g;
    }
    c->in_S[c->S[k]] = 0;
    if (k != last) {
        c->S[k] = c->S[last];
        for (int64_t b = 0; b < s; b++) Ci[k * m + b] = Ci[last * m + b];
        for (int64_t a = 0; a < s; a++) Ci[a * m + k] = Ci[a * m + last];
        for (int d = 0; d < 3; d++) c->NAS[3 * k + d] = c->NAS[3 * last + d];
    }
    return last;
}

static void solve(ctx_t *c, int64_t s)              /* target = tlo[S]; lam = C^-1 target */
{
    const int64_t m = c->smax;
    for (int64_t k = 0; k < s; k++) c->target[k] = c->tlo[c->S[k]];
    for (int64_t a = 0; a < s; a++) {
        double acc = 0.0;
        for (int64_t b = 0; b < s; b++) acc += c->Cinv[a * m + b] * c->target[b];
        c->lam[a] = acc;
    }
}

/* One step. q3: probe centre (3) m; s, sat: the state's |S| and saturated flag.
 * Returns 2 * (new s) + (new saturated). */
int64_t contact_step(ctx_t *c, const double *q3, double radius, int64_t s, int sat,
                     int displacement, int max_changes)
{
    const int64_t n = c->n;
    double q[5];
    for (int d = 0; d < 3; d++) q[d] = q3[d] - c->X0[d];
    q[3] = 1.0;
    q[4] = radius * radius - (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    int64_t *cand = c->cand, nc = 0;
    for (int64_t i = 0; i < n; i++) {
        const double *pe = c->P5 + 5 * i, *pb = c->P5 + 5 * (n + i);
        double e = pe[0] * q[0] + pe[1] * q[1] + pe[2] * q[2] + pe[3] * q[3] + pe[4] * q[4];
        double mb = pb[0] * q[0] + pb[1] * q[1] + pb[2] * q[2] + pb[3] * q[3] + pb[4] * q[4];
        double di = mb * mb + e, sq = sqrt(di > 0.0 ? di : 0.0);
        c->disc[i] = di;
        c->tlo[i] = mb - sq;
        c->thi[i] = mb + sq;
        if (di > 0.0) cand[nc++] = i;
    }
    const double eps = 1e-9 * radius;
    int fresh = 0;
    for (int it = 0; it < max_changes; it++) {
        const double *tlo = c->tlo, *thi = c->thi;
        double best = -INFINITY;
        int64_t bi = 0;
        if (s) {
            int64_t k = 0;
            for (int64_t j = 0; j < s; j++) {
                c->row[j] = c->disc[c->S[j]];
                if (c->row[j] < c->row[k]) k = j;
            }
            if (c->row[k] <= 0.0) { s = rem(c, s, k); fresh = 0; continue; }
            solve(c, s);
            fresh = 1;
            k = 0;
            for (int64_t j = 1; j < s; j++) if (c->lam[j] > c->lam[k]) k = j;
            if (c->lam[k] > 0.0) { s = rem(c, s, k); fresh = 0; continue; }
            double *z = c->z;
            for (int64_t ci = 0; ci < nc; ci++) {
                const int64_t r = cand[ci];
                double acc = 0.0;
                for (int64_t j = 0; j < s; j++) acc += c->Cn[r + c->S[j] * n] * c->lam[j];
                z[r] = acc;
            }
            for (int64_t ci = 0; ci < nc; ci++) {
                const int64_t r = cand[ci];
                double p = (z[r] >= thi[r] || c->in_S[r]) ? 0.0 : z[r] - tlo[r];
                c->pen[r] = p;
                if (p > best) { best = p; bi = r; }
            }
        } else {
            for (int64_t ci = 0; ci < nc; ci++) {
                const int64_t r = cand[ci];
                double p = (thi[r] <= 0.0) ? 0.0 : -tlo[r];
                c->pen[r] = p;
                if (p > best) { best = p; bi = r; }
            }
        }
        if (best <= eps || sat) break;
        s = add(c, s, bi, &sat);
        fresh = 0;
    }
    if (s) {
        if (!fresh) solve(c, s);
        for (int d = 0; d < 3; d++) {
            double acc = 0.0;
            for (int64_t k = 0; k < s; k++) acc += c->lam[k] * c->NAS[3 * k + d];
            c->force[d] = acc;
        }
    } else {
        c->force[0] = c->force[1] = c->force[2] = 0.0;
    }
    if (displacement) {
        double *u = c->u;
        for (int64_t r = 0; r < 3 * n; r++) u[r] = 0.0;
        for (int64_t k = 0; k < s; k++) {
            const double *col = c->W + c->S[k] * 3 * n, lk = c->lam[k];
            for (int64_t r = 0; r < 3 * n; r++) u[r] += col[r] * lk;
        }
    }
    return 2 * s + (sat ? 1 : 0);
}
