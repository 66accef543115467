/* IGRF synthesis kernel, instantiated once in double (igrf.c) and once in float (igrf_float.c).
 * The includer defines:
 *   IGRF_REAL    the floating type
 *   IGRF_MODEL   the model struct type (ts_igrf_model_t or ts_igrf_model_f_t)
 *   IGRF_SUFFIX  appended to the names of the generated static functions (_d, _f)
 *   IGRF_SQRT    sqrt or sqrtf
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
#define IGRF_CAT_(a, b) a##b
#define IGRF_CAT(a, b) IGRF_CAT_(a, b)
#define IGRF_FN(name) IGRF_CAT(name, IGRF_SUFFIX)

static void IGRF_FN(igrf_synth)(const IGRF_MODEL *mdl, IGRF_REAL dt_yr, unsigned nmax, IGRF_REAL ct,
                                IGRF_REAL st, IGRF_REAL cl, IGRF_REAL sl, IGRF_REAL r_km,
                                IGRF_REAL b_sph[3])
{
    IGRF_REAL ar[TS_IGRF_NMAX + 1]; /* (a/r)^(n+2) */
    const IGRF_REAL ratio = (IGRF_REAL)TS_IGRF_A_KM / r_km;
    ar[0] = ratio * ratio;
    for (unsigned n = 1; n <= nmax; n++)
        ar[n] = ar[n - 1u] * ratio;

    /* m = 0: zonal terms, B_phi gets nothing */
    IGRF_REAL br = 0, bt = 0, bp = 0;
    IGRF_REAL p1 = 1, p2 = 0, dp1 = 0, dp2 = 0; /* P_(n-1), P_(n-2) and derivatives */
    unsigned k = 0;                             /* TS_IGRF_IDX(n, 0) */
    for (unsigned n = 1; n <= nmax; n++) {
        k += n;
        const IGRF_REAL p = IGRF_REC_A[k] * ct * p1 - IGRF_REC_B[k] * p2;
        const IGRF_REAL dp = IGRF_REC_A[k] * (ct * dp1 - st * p1) - IGRF_REC_B[k] * dp2;
        const IGRF_REAL g = mdl->g_nT[k] + mdl->gdot_nTpyr[k] * dt_yr;
        br += (IGRF_REAL)(n + 1u) * ar[n] * g * p;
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
        if (m >= 2u)
            qmm *= IGRF_REC_D[kmm] * st;
        const IGRF_REAL c_next = cm * cl - sm * sl;
        sm = sm * cl + cm * sl;
        cm = c_next;
        IGRF_REAL q1 = 0, q2 = 0; /* Q_(n-1)^m, Q_(n-2)^m */
        IGRF_REAL sr = 0, st_sum = 0, sp = 0;
        k = kmm;
        for (unsigned n = m; n <= nmax; n++) {
            const IGRF_REAL q = (n == m) ? qmm : IGRF_REC_A[k] * ct * q1 - IGRF_REC_B[k] * q2;
            const IGRF_REAL dp = (IGRF_REAL)n * ct * q - IGRF_REC_C[k] * q1;
            const IGRF_REAL g = mdl->g_nT[k] + mdl->gdot_nTpyr[k] * dt_yr;
            const IGRF_REAL h = mdl->h_nT[k] + mdl->hdot_nTpyr[k] * dt_yr;
            const IGRF_REAL gc = ar[n] * (g * cm + h * sm);
            const IGRF_REAL gs = ar[n] * (g * sm - h * cm);
            sr += (IGRF_REAL)(n + 1u) * gc * q;
            st_sum += gc * dp;
            sp += gs * q;
            q2 = q1;
            q1 = q;
            k += n + 1u;
        }
        br += st * sr;
        bt -= st_sum;
        bp += (IGRF_REAL)m * sp;
    }
    b_sph[0] = br;
    b_sph[1] = bt;
    b_sph[2] = bp;
}

/* Common argument checks; TS_OK, or the status to return with the output untouched. */
static ts_status_t IGRF_FN(check_args)(const IGRF_MODEL *m, IGRF_REAL year, unsigned degree)
{
    if (!m)
        return TS_ERR_ARG;
    if (degree < 1U || degree > m->nmax || !isfinite(year))
        return TS_ERR_RANGE;
    return TS_OK;
}

/* TS_ERR_LIMIT outside the model's validity interval (the field is still produced). */
static ts_status_t IGRF_FN(validity)(const IGRF_MODEL *m, IGRF_REAL year)
{
    return (year < m->valid_from_yr || year > m->valid_to_yr) ? TS_ERR_LIMIT : TS_OK;
}

/* Spherical (r, theta, phi) components to ECEF at colatitude/longitude cosines and sines. */
static void IGRF_FN(sph_to_ecef)(const IGRF_REAL b_sph[3], IGRF_REAL ct, IGRF_REAL st, IGRF_REAL cl,
                                 IGRF_REAL sl, IGRF_REAL b_ecef[3])
{
    const IGRF_REAL b_rho = b_sph[0] * st + b_sph[1] * ct; /* horizontal-plane radial */
    b_ecef[0] = b_rho * cl - b_sph[2] * sl;
    b_ecef[1] = b_rho * sl + b_sph[2] * cl;
    b_ecef[2] = b_sph[0] * ct - b_sph[1] * st;
}

/* ECEF entry: cos/sin of colatitude and longitude straight from the position (no trigonometric
 * call). Non-finite positions fail the radius range check (NaN compares false). */
static ts_status_t IGRF_FN(igrf_ecef)(const IGRF_MODEL *m, IGRF_REAL year, unsigned degree,
                                      const IGRF_REAL r_ecef_km[3], IGRF_REAL b_ecef_nT[3])
{
    ts_status_t st = IGRF_FN(check_args)(m, year, degree);
    if (st != TS_OK)
        return st;
    if (!r_ecef_km || !b_ecef_nT)
        return TS_ERR_ARG;
    const IGRF_REAL rho2 = r_ecef_km[0] * r_ecef_km[0] + r_ecef_km[1] * r_ecef_km[1];
    const IGRF_REAL r_km = IGRF_SQRT(rho2 + r_ecef_km[2] * r_ecef_km[2]);
    if (!(r_km >= (IGRF_REAL)1000) || !(r_km <= (IGRF_REAL)1.0e6))
        return TS_ERR_RANGE;
    const IGRF_REAL rho = IGRF_SQRT(rho2);
    IGRF_REAL cl = 1, sl = 0; /* within r*1e-6 of the polar axis (< 7 mm in LEO): longitude 0 */
    if (rho > (IGRF_REAL)1e-6 * r_km) {
        cl = r_ecef_km[0] / rho;
        sl = r_ecef_km[1] / rho;
    }
    const IGRF_REAL ct = r_ecef_km[2] / r_km, stt = rho / r_km;
    IGRF_REAL b_sph[3];
    IGRF_FN(igrf_synth)(m, year - m->epoch_yr, degree, ct, stt, cl, sl, r_km, b_sph);
    IGRF_FN(sph_to_ecef)(b_sph, ct, stt, cl, sl, b_ecef_nT);
    return IGRF_FN(validity)(m, year);
}
