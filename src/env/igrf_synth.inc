/* IGRF synthesis kernel, instantiated once in double (igrf.c) and once in float (igrf_float.c).
 * The includer defines:
 *   IGRF_REAL   the floating type
 *   IGRF_MODEL  the model struct type (ts_igrf_model_t or ts_igrf_model_f_t)
 *   IGRF_SYNTH  the name of the generated static function
 *   IGRF_REC_A, IGRF_REC_B, IGRF_REC_C, IGRF_REC_D  the recursion factor tables
 *
 * Spherical components of B at colatitude theta (ct = cos, st = sin), longitude lambda
 * (cl = cos, sl = sin), radius r_km, coefficients at t0 + dt_yr (docs/env.md eqs. 1-7):
 *   B_r     =  sum (n+1) (a/r)^(n+2) sum_m (g cos m lambda + h sin m lambda) P_n^m
 *   B_theta = -sum (a/r)^(n+2) sum_m (g cos m lambda + h sin m lambda) dP_n^m/dtheta
 *   B_phi   =  sum (a/r)^(n+2) sum_m m (g sin m lambda - h cos m lambda) P_n^m / sin theta
 * m = 0 recurs on P_n^0 and its theta-derivative (eq. 3, differentiated); m >= 1 recurs on
 * Q_n^m = P_n^m / sin(theta) (eq. 4: same recursion, so no division and no pole singularity),
 * with P = st Q and dP/dtheta = n ct Q_n^m - sqrt(n^2-m^2) Q_(n-1)^m (eq. 5).
 * cos/sin(m lambda) come from the angle-addition recursion: no trigonometric call in the loops.
 */
static void IGRF_SYNTH(const IGRF_MODEL *mdl, IGRF_REAL dt_yr, unsigned nmax, IGRF_REAL ct,
                       IGRF_REAL st, IGRF_REAL cl, IGRF_REAL sl, IGRF_REAL r_km,
                       IGRF_REAL b_sph[3])
{
    IGRF_REAL ar[TS_IGRF_NMAX + 1]; /* (a/r)^(n+2) */
    const IGRF_REAL ratio = (IGRF_REAL)TS_IGRF_A_KM / r_km;
    ar[0] = ratio * ratio;
    for (unsigned n = 1; n <= nmax; n++)
        ar[n] = ar[n - 1] * ratio;

    /* m = 0: zonal terms, B_phi gets nothing */
    IGRF_REAL br = 0, bt = 0, bp = 0;
    IGRF_REAL p1 = 1, p2 = 0, dp1 = 0, dp2 = 0; /* P_(n-1), P_(n-2) and derivatives */
    unsigned k = 0;                             /* TS_IGRF_IDX(n, 0) */
    for (unsigned n = 1; n <= nmax; n++) {
        k += n;
        const IGRF_REAL p = IGRF_REC_A[k] * ct * p1 - IGRF_REC_B[k] * p2;
        const IGRF_REAL dp = IGRF_REC_A[k] * (ct * dp1 - st * p1) - IGRF_REC_B[k] * dp2;
        const IGRF_REAL g = mdl->g_nT[k] + mdl->gdot_nTpyr[k] * dt_yr;
        br += (IGRF_REAL)(n + 1) * ar[n] * g * p;
        bt -= ar[n] * g * dp;
        p2 = p1;
        p1 = p;
        dp2 = dp1;
        dp1 = dp;
    }

    /* m >= 1: sectoral and tesseral terms on Q = P / sin(theta) */
    IGRF_REAL cm = 1, sm = 0, qmm = 1; /* cos(m lambda), sin(m lambda), Q_m^m */
    for (unsigned m = 1; m <= nmax; m++) {
        const unsigned kmm = TS_IGRF_IDX(m, m);
        if (m >= 2)
            qmm *= IGRF_REC_D[kmm] * st;
        const IGRF_REAL c_next = cm * cl - sm * sl;
        sm = sm * cl + cm * sl;
        cm = c_next;
        IGRF_REAL q1 = 0, q2 = 0; /* Q_(n-1)^m, Q_(n-2)^m */
        IGRF_REAL sr = 0, st_sum = 0, sp = 0;
        k = kmm;
        for (unsigned n = m; n <= nmax; n++) {
            const IGRF_REAL q =
                (n == m) ? qmm : IGRF_REC_A[k] * ct * q1 - IGRF_REC_B[k] * q2;
            const IGRF_REAL dp = (IGRF_REAL)n * ct * q - IGRF_REC_C[k] * q1;
            const IGRF_REAL g = mdl->g_nT[k] + mdl->gdot_nTpyr[k] * dt_yr;
            const IGRF_REAL h = mdl->h_nT[k] + mdl->hdot_nTpyr[k] * dt_yr;
            const IGRF_REAL gc = ar[n] * (g * cm + h * sm);
            const IGRF_REAL gs = ar[n] * (g * sm - h * cm);
            sr += (IGRF_REAL)(n + 1) * gc * q;
            st_sum += gc * dp;
            sp += gs * q;
            q2 = q1;
            q1 = q;
            k += n + 1;
        }
        br += st * sr;
        bt -= st_sum;
        bp += (IGRF_REAL)m * sp;
    }
    b_sph[0] = br;
    b_sph[1] = bt;
    b_sph[2] = bp;
}
