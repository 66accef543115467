/* topspin-igrf: geomagnetic field from the onboard IGRF synthesis.
 *
 *   topspin-igrf --date DECIMAL_YEAR (--geodetic LAT LON ALT_KM | --geocentric LAT LON R_KM)
 *                [--degree N] [--coeffs FILE] [--float]
 *   topspin-igrf --batch [--degree N] [--coeffs FILE] [--float]   (lines on stdin:
 *                "DECIMAL_YEAR gd|gc LAT LON ALT_OR_R", one output line each)
 *
 * Prints "X Y Z" in nT (north, east, down; geodetic NED for --geodetic, geocentric NED for
 * --geocentric). Angles in degrees. --coeffs reads an IGRF coefficient file in the standard
 * text table format (igrfNNcoeffs.txt), in SHC format (IGRF14.shc), or a WMM .COF file.
 * Without --coeffs the built-in IGRF-14 table (data/igrf/IGRF14.shc) is used. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "topspin/ephem.h"
#include "topspin/igrf.h"

#define MAX_EPOCHS 64
#define MAX_LINE 4096

typedef struct {
    double epoch[MAX_EPOCHS];
    double g[MAX_EPOCHS][TS_IGRF_NCOEF];
    double h[MAX_EPOCHS][TS_IGRF_NCOEF];
    ts_igrf_table_t table;
    ts_igrf_model_t wmm; /* for a .COF file: one epoch + SV */
    int is_wmm;
} coeffs_t;

static coeffs_t g_file; /* host tool: one file per run */

static int fail(const char *msg, const char *arg)
{
    fprintf(stderr, "topspin-igrf: %s%s%s\n", msg, arg ? ": " : "", arg ? arg : "");
    return 2;
}

static int split(char *line, char **tok, int max)
{
    int n = 0;
    for (char *p = strtok(line, " \t\r\n,"); p && n < max; p = strtok(NULL, " \t\r\n,"))
        tok[n++] = p;
    return n;
}

static int store_coef(coeffs_t *c, int is_h, int n, int m, int e, double v)
{
    if (n < 1 || n > TS_IGRF_NMAX || m < 0 || m > n || e < 0 || e >= MAX_EPOCHS)
        return -1;
    (is_h ? c->h : c->g)[e][TS_IGRF_IDX(n, m)] = v;
    return 0;
}

/* IGRF text table: "g/h n m 1900.0 ... 2025.0 2025-30" header, rows "g|h n m v... sv". The
 * SV column becomes one more epoch 5 years after the last (as in the SHC file). */
static int parse_igrf_txt(FILE *f, coeffs_t *c)
{
    char line[MAX_LINE], *tok[MAX_EPOCHS + 8];
    int ne = 0, nmax = 0;
    while (fgets(line, sizeof line, f)) {
        int nt = split(line, tok, MAX_EPOCHS + 8);
        if (nt < 4 || tok[0][0] == '#')
            continue;
        if (strcmp(tok[0], "g/h") == 0) {
            ne = nt - 4; /* last column is the SV */
            if (ne < 1 || ne + 1 > MAX_EPOCHS)
                return -1;
            for (int e = 0; e < ne; e++)
                c->epoch[e] = atof(tok[3 + e]);
            continue;
        }
        if ((strcmp(tok[0], "g") != 0 && strcmp(tok[0], "h") != 0) || ne == 0 || nt != ne + 4)
            continue;
        int n = atoi(tok[1]), m = atoi(tok[2]), is_h = tok[0][0] == 'h';
        double sv = atof(tok[nt - 1]);
        for (int e = 0; e < ne; e++)
            if (store_coef(c, is_h, n, m, e, atof(tok[3 + e])) != 0)
                return -1;
        if (store_coef(c, is_h, n, m, ne, atof(tok[3 + ne - 1]) + 5.0 * sv) != 0)
            return -1;
        nmax = n > nmax ? n : nmax;
    }
    if (ne == 0 || nmax == 0)
        return -1;
    c->epoch[ne] = c->epoch[ne - 1] + 5.0;
    c->table.n_epochs = (uint8_t)(ne + 1);
    c->table.nmax = (uint8_t)nmax;
    return 0;
}

/* SHC: comment lines '#', header "nmin nmax ntimes order step start end", the epochs row,
 * then rows "n m v(epoch 1) ... v(epoch N)" with m < 0 for h. */
static int parse_shc(FILE *f, coeffs_t *c)
{
    char line[MAX_LINE], *tok[MAX_EPOCHS + 8];
    int stage = 0, ne = 0, nmax = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#')
            continue;
        int nt = split(line, tok, MAX_EPOCHS + 8);
        if (nt == 0)
            continue;
        if (stage == 0) {
            ne = nt >= 3 ? atoi(tok[2]) : 0;
            if (ne < 2 || ne > MAX_EPOCHS)
                return -1;
            stage = 1;
        } else if (stage == 1) {
            if (nt != ne)
                return -1;
            for (int e = 0; e < ne; e++)
                c->epoch[e] = atof(tok[e]);
            stage = 2;
        } else {
            if (nt != ne + 2)
                return -1;
            int n = atoi(tok[0]), m = atoi(tok[1]);
            for (int e = 0; e < ne; e++)
                if (store_coef(c, m < 0, n, abs(m), e, atof(tok[2 + e])) != 0)
                    return -1;
            nmax = n > nmax ? n : nmax;
        }
    }
    if (stage != 2 || nmax == 0)
        return -1;
    c->table.n_epochs = (uint8_t)ne;
    c->table.nmax = (uint8_t)nmax;
    return 0;
}

/* WMM .COF: "  2025.0  WMM-2025  11/13/2024", rows "n m g h gdot hdot", end "9999...". */
static int parse_cof(FILE *f, coeffs_t *c)
{
    char line[MAX_LINE], *tok[16];
    ts_igrf_model_t *m = &c->wmm;
    memset(m, 0, sizeof *m);
    int have_epoch = 0;
    while (fgets(line, sizeof line, f)) {
        int nt = split(line, tok, 16);
        if (nt == 0)
            continue;
        if (!have_epoch) {
            m->epoch_yr = atof(tok[0]);
            have_epoch = 1;
            continue;
        }
        if (strncmp(tok[0], "9999", 4) == 0)
            break;
        if (nt < 6)
            return -1;
        int n = atoi(tok[0]), j = atoi(tok[1]);
        if (n < 1 || n > TS_IGRF_NMAX || j < 0 || j > n)
            return -1;
        int k = TS_IGRF_IDX(n, j);
        m->g_nT[k] = atof(tok[2]);
        m->h_nT[k] = atof(tok[3]);
        m->gdot_nTpyr[k] = atof(tok[4]);
        m->hdot_nTpyr[k] = atof(tok[5]);
        m->nmax = (uint8_t)(n > m->nmax ? n : m->nmax);
    }
    if (!have_epoch || m->nmax == 0)
        return -1;
    m->valid_from_yr = m->epoch_yr;
    m->valid_to_yr = m->epoch_yr + 5.0;
    c->is_wmm = 1;
    return 0;
}

static int load_coeffs(const char *path, coeffs_t *c)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char first[MAX_LINE] = "";
    int kind = 0; /* 0 = txt, 1 = shc, 2 = cof */
    while (fgets(first, sizeof first, f)) {
        char *tok[8];
        char copy[MAX_LINE];
        strcpy(copy, first);
        int nt = split(copy, tok, 8);
        if (nt == 0)
            continue;
        if (first[0] == '#') {
            if (strstr(first, "IGRF") && strstr(path, ".shc"))
                kind = 1;
            continue;
        }
        if (nt == 3 && strstr(tok[1], "WMM"))
            kind = 2;
        else if (nt == 7 && strchr(tok[0], '.') == NULL && strchr(tok[5], '.') != NULL)
            kind = 1; /* SHC header "1 13 27 2 1 1900.0 2030.0" */
        break;
    }
    rewind(f);
    c->table.epoch_yr = c->epoch;
    c->table.g_nT = (const double(*)[TS_IGRF_NCOEF])c->g;
    c->table.h_nT = (const double(*)[TS_IGRF_NCOEF])c->h;
    int rc = kind == 2 ? parse_cof(f, c) : kind == 1 ? parse_shc(f, c) : parse_igrf_txt(f, c);
    fclose(f);
    return rc;
}

typedef struct {
    double year;
    int geodetic;
    double lat_deg, lon_deg, alt;
} point_t;

/* One evaluation; prints "X Y Z". Returns 0, or 1 on a refused input. */
static int eval_point(const coeffs_t *c, const point_t *p, int degree, int use_float)
{
    ts_igrf_model_t model;
    if (c && c->is_wmm)
        model = c->wmm;
    else if (ts_igrf_model_from_table(c ? &c->table : &ts_igrf14_table, p->year, &model) != TS_OK)
        return fprintf(stderr, "topspin-igrf: date %.4f outside the model\n", p->year), 1;
    unsigned deg = degree > 0 ? (unsigned)degree : model.nmax;
    double lat = p->lat_deg * TS_DEG2RAD, lon = p->lon_deg * TS_DEG2RAD, b[3];
    ts_status_t st;
    if (!use_float) {
        ts_igrf_field_t fld;
        st = p->geodetic ? ts_igrf_geodetic(&model, p->year, deg, lat, lon, p->alt, &fld)
                         : ts_igrf_geocentric(&model, p->year, deg, lat, lon, p->alt, &fld);
        memcpy(b, fld.b_ned_nT, sizeof b);
    } else {
        /* float synthesis on the ECEF position, rotated to the requested local frame */
        double r[3] = {p->alt * cos(lat) * cos(lon), p->alt * cos(lat) * sin(lon),
                       p->alt * sin(lat)};
        if (p->geodetic)
            ts_geodetic_to_ecef(lat, lon, p->alt, r);
        ts_igrf_model_f_t mf;
        ts_igrf_model_to_float(&model, &mf);
        float rf[3] = {(float)r[0], (float)r[1], (float)r[2]}, bf[3];
        st = ts_igrf_ecef_f(&mf, (float)p->year, deg, rf, bf);
        double be[3] = {bf[0], bf[1], bf[2]};
        ts_m3_t A;
        ts_dcm_ned_from_ecef(lat, lon, &A);
        ts_m3_mul_v3(b, &A, be);
    }
    if (st != TS_OK && st != TS_ERR_LIMIT)
        return fprintf(stderr, "topspin-igrf: refused (%s)\n", ts_status_name(st)), 1;
    printf("%.4f %.4f %.4f\n", b[0], b[1], b[2]);
    return 0;
}

static int run_batch(const coeffs_t *c, int degree, int use_float)
{
    char line[512], kind[8];
    int bad = 0;
    while (fgets(line, sizeof line, stdin)) {
        point_t p;
        if (sscanf(line, "%lf %7s %lf %lf %lf", &p.year, kind, &p.lat_deg, &p.lon_deg, &p.alt) != 5)
            continue;
        p.geodetic = strcmp(kind, "gd") == 0;
        if (eval_point(c, &p, degree, use_float) != 0) {
            printf("nan nan nan\n");
            bad = 1;
        }
    }
    return bad;
}

int main(int argc, char **argv)
{
    point_t p = {0};
    int have_date = 0, have_pos = 0, degree = 0, use_float = 0, batch = 0;
    const char *coeffs = NULL;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--date") == 0 && i + 1 < argc) {
            p.year = atof(argv[++i]);
            have_date = 1;
        } else if ((strcmp(a, "--geodetic") == 0 || strcmp(a, "--geocentric") == 0) &&
                   i + 3 < argc) {
            p.geodetic = strcmp(a, "--geodetic") == 0;
            p.lat_deg = atof(argv[++i]);
            p.lon_deg = atof(argv[++i]);
            p.alt = atof(argv[++i]);
            have_pos = 1;
        } else if (strcmp(a, "--degree") == 0 && i + 1 < argc) {
            degree = atoi(argv[++i]);
            if (degree < 1 || degree > TS_IGRF_NMAX)
                return fail("--degree must be 1..13", argv[i]);
        } else if (strcmp(a, "--coeffs") == 0 && i + 1 < argc) {
            coeffs = argv[++i];
        } else if (strcmp(a, "--float") == 0) {
            use_float = 1;
        } else if (strcmp(a, "--batch") == 0) {
            batch = 1;
        } else {
            return fail("usage: --date YEAR (--geodetic LAT LON ALT_KM | --geocentric LAT LON "
                        "R_KM) [--degree N] [--coeffs FILE] [--float] | --batch",
                        a);
        }
    }
    if (coeffs && load_coeffs(coeffs, &g_file) != 0)
        return fail("cannot read coefficient file", coeffs);
    const coeffs_t *c = coeffs ? &g_file : NULL;
    if (batch)
        return run_batch(c, degree, use_float);
    if (!have_date || !have_pos)
        return fail("--date and --geodetic/--geocentric are required", NULL);
    return eval_point(c, &p, degree, use_float);
}
