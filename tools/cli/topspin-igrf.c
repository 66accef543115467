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
 * Without --coeffs the built-in IGRF-14 table (data/igrf/IGRF14.shc) is used.
 * Numbers are parsed strictly (cli_num.h): LAT in [-90, 90] deg, LON in [-360, 360] deg, ALT_KM
 * in [-500, 1e6], R_KM in [5800, 1e6]; the message names the option and range. A --coeffs file
 * is validated on load: every number finite, degree 1..13, every g (and h, m > 0) coefficient
 * of every degree up to the file's present in every epoch, no short rows; the message gives
 * FILE:LINE. Exit 0; 1 a refused point; 2 usage or a bad coefficient file. --help: usage, exit 0.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "topspin/ephem.h"
#include "topspin/igrf.h"
#include "cli_num.h"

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

/* Load-time validation state: which coefficients were given, where the first error is. */
static struct {
    const char *path;
    int line;
    char why[160];
    unsigned char have[2][TS_IGRF_NCOEF]; /* [g/h][idx] */
} g_load;

static int load_error(const char *why)
{
    if (!g_load.why[0])
        snprintf(g_load.why, sizeof g_load.why, "%s", why);
    return -1;
}

/* A strictly parsed finite number of a coefficient file, or a recorded error. */
static int file_num(const char *tok, double *out)
{
    char *end = NULL;
    *out = strtod(tok, &end);
    if (end == tok || *end != '\0' || !isfinite(*out))
        return load_error("not a finite number");
    return 0;
}

static int file_int(const char *tok, int *out)
{
    double d;
    if (file_num(tok, &d) != 0 || d != floor(d) || fabs(d) > 1e6)
        return load_error("not an integer");
    *out = (int)d;
    return 0;
}

/* Every g(n, m) for n <= nmax and every h(n, m) with m > 0 given. */
static int check_complete(int nmax)
{
    if (nmax < 1 || nmax > TS_IGRF_NMAX)
        return load_error("degree outside 1..13");
    for (int n = 1; n <= nmax; n++)
        for (int m = 0; m <= n; m++)
            if (!g_load.have[0][TS_IGRF_IDX(n, m)] ||
                (m > 0 && !g_load.have[1][TS_IGRF_IDX(n, m)])) {
                g_load.line = 0;
                snprintf(g_load.why, sizeof g_load.why,
                         "coefficient %c(%d,%d) missing (file truncated? degree %d needs %d rows)",
                         g_load.have[0][TS_IGRF_IDX(n, m)] ? 'h' : 'g', n, m, nmax,
                         nmax * (nmax + 2));
                return -1;
            }
    return 0;
}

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
    if (n < 1 || n > TS_IGRF_NMAX || m < 0 || m > n || e < 0 || e >= MAX_EPOCHS || (is_h && m == 0))
        return load_error("degree/order outside 1..13, 0..n (or h with m = 0)");
    (is_h ? c->h : c->g)[e][TS_IGRF_IDX(n, m)] = v;
    g_load.have[is_h][TS_IGRF_IDX(n, m)] = 1;
    return 0;
}

/* IGRF text table: "g/h n m 1900.0 ... 2025.0 2025-30" header, rows "g|h n m v... sv". The
 * SV column becomes one more epoch 5 years after the last (as in the SHC file). */
static int parse_igrf_txt(FILE *f, coeffs_t *c)
{
    char line[MAX_LINE], *tok[MAX_EPOCHS + 8];
    int ne = 0, nmax = 0;
    while (fgets(line, sizeof line, f)) {
        g_load.line++;
        int nt = split(line, tok, MAX_EPOCHS + 8);
        if (nt < 4 || tok[0][0] == '#')
            continue;
        if (strcmp(tok[0], "g/h") == 0) {
            ne = nt - 4; /* last column is the SV */
            if (ne < 1 || ne + 1 > MAX_EPOCHS)
                return load_error("too many or too few epochs");
            for (int e = 0; e < ne; e++)
                if (file_num(tok[3 + e], &c->epoch[e]) != 0)
                    return -1;
            continue;
        }
        if ((strcmp(tok[0], "g") != 0 && strcmp(tok[0], "h") != 0) || ne == 0)
            continue;
        if (nt != ne + 4)
            return load_error("row has the wrong number of values");
        int n, m, is_h = tok[0][0] == 'h';
        double sv, v[MAX_EPOCHS];
        if (file_int(tok[1], &n) != 0 || file_int(tok[2], &m) != 0 || file_num(tok[nt - 1], &sv))
            return -1;
        for (int e = 0; e < ne; e++)
            if (file_num(tok[3 + e], &v[e]) != 0 || store_coef(c, is_h, n, m, e, v[e]) != 0)
                return -1;
        if (store_coef(c, is_h, n, m, ne, v[ne - 1] + 5.0 * sv) != 0)
            return -1;
        nmax = n > nmax ? n : nmax;
    }
    if (ne == 0)
        return load_error("no 'g/h n m' header line");
    if (check_complete(nmax) != 0)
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
        g_load.line++;
        if (line[0] == '#')
            continue;
        int nt = split(line, tok, MAX_EPOCHS + 8);
        if (nt == 0)
            continue;
        if (stage == 0) {
            if (nt < 3 || file_int(tok[2], &ne) != 0 || ne < 2 || ne > MAX_EPOCHS)
                return load_error("SHC header: epoch count not 2..64");
            stage = 1;
        } else if (stage == 1) {
            if (nt != ne)
                return load_error("SHC epochs row: wrong number of epochs");
            for (int e = 0; e < ne; e++)
                if (file_num(tok[e], &c->epoch[e]) != 0)
                    return -1;
            stage = 2;
        } else {
            if (nt != ne + 2)
                return load_error("row has the wrong number of values");
            int n, m;
            if (file_int(tok[0], &n) != 0 || file_int(tok[1], &m) != 0)
                return -1;
            for (int e = 0; e < ne; e++) {
                double v;
                if (file_num(tok[2 + e], &v) != 0 || store_coef(c, m < 0, n, abs(m), e, v) != 0)
                    return -1;
            }
            nmax = n > nmax ? n : nmax;
        }
    }
    if (stage != 2)
        return load_error("SHC file without header and epochs rows");
    if (check_complete(nmax) != 0)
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
        g_load.line++;
        int nt = split(line, tok, 16);
        if (nt == 0)
            continue;
        if (!have_epoch) {
            if (file_num(tok[0], &m->epoch_yr) != 0)
                return -1;
            have_epoch = 1;
            continue;
        }
        if (strncmp(tok[0], "9999", 4) == 0)
            break;
        if (nt < 6)
            return load_error("row has fewer than 6 values (n m g h gdot hdot)");
        int n, j;
        double v[4];
        if (file_int(tok[0], &n) != 0 || file_int(tok[1], &j) != 0)
            return -1;
        if (n < 1 || n > TS_IGRF_NMAX || j < 0 || j > n)
            return load_error("degree/order outside 1..13, 0..n");
        for (int q = 0; q < 4; q++)
            if (file_num(tok[2 + q], &v[q]) != 0)
                return -1;
        int k = TS_IGRF_IDX(n, j);
        m->g_nT[k] = v[0];
        m->h_nT[k] = v[1];
        m->gdot_nTpyr[k] = v[2];
        m->hdot_nTpyr[k] = v[3];
        g_load.have[0][k] = g_load.have[1][k] = 1;
        m->nmax = (uint8_t)(n > m->nmax ? n : m->nmax);
    }
    if (!have_epoch)
        return load_error("empty file");
    if (check_complete(m->nmax) != 0)
        return -1;
    m->valid_from_yr = m->epoch_yr;
    m->valid_to_yr = m->epoch_yr + 5.0;
    c->is_wmm = 1;
    return 0;
}

static int load_coeffs(const char *path, coeffs_t *c)
{
    memset(&g_load, 0, sizeof g_load);
    g_load.path = path;
    FILE *f = fopen(path, "r");
    if (!f)
        return load_error("cannot open");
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
    g_load.line = 0;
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

/* Position ranges (one table for the CLI and --batch lines). */
static int check_point(const point_t *p, const char *opt, char **txt)
{
    char nm[4][48];
    double v;
    snprintf(nm[0], sizeof nm[0], "%s DECIMAL_YEAR", opt);
    snprintf(nm[1], sizeof nm[1], "%s LAT", opt);
    snprintf(nm[2], sizeof nm[2], "%s LON", opt);
    snprintf(nm[3], sizeof nm[3], "%s %s", opt, p->geodetic ? "ALT_KM" : "R_KM");
    if (ts_cli_num(nm[0], txt[0], 0.0, 3000.0, "", &v) != 0 ||
        ts_cli_num(nm[1], txt[1], -90.0, 90.0, "deg", &v) != 0 ||
        ts_cli_num(nm[2], txt[2], -360.0, 360.0, "deg", &v) != 0)
        return -1;
    return p->geodetic ? ts_cli_num(nm[3], txt[3], -500.0, 1e6, "km", &v)
                       : ts_cli_num(nm[3], txt[3], 5800.0, 1e6, "km", &v);
}

static int run_batch(const coeffs_t *c, int degree, int use_float)
{
    char line[512], kind[8], t[4][64];
    int bad = 0, lineno = 0;
    while (fgets(line, sizeof line, stdin)) {
        point_t p;
        lineno++;
        if (sscanf(line, "%63s %7s %63s %63s %63s", t[0], kind, t[1], t[2], t[3]) != 5) {
            fprintf(stderr, "topspin-igrf: stdin:%d: expected DECIMAL_YEAR gd|gc LAT LON ALT\n",
                    lineno);
            printf("nan nan nan\n");
            bad = 1;
            continue;
        }
        char where[32], *txt[4] = {t[0], t[1], t[2], t[3]};
        snprintf(where, sizeof where, "stdin:%d", lineno);
        p.geodetic = strcmp(kind, "gd") == 0;
        if ((!p.geodetic && strcmp(kind, "gc") != 0) || check_point(&p, where, txt) != 0) {
            printf("nan nan nan\n");
            bad = 1;
            continue;
        }
        p.year = strtod(t[0], NULL);
        p.lat_deg = strtod(t[1], NULL);
        p.lon_deg = strtod(t[2], NULL);
        p.alt = strtod(t[3], NULL);
        if (eval_point(c, &p, degree, use_float) != 0) {
            printf("nan nan nan\n");
            bad = 1;
        }
    }
    return bad;
}

static const char *const k_usage =
    "usage: topspin-igrf --date DECIMAL_YEAR (--geodetic LAT_DEG LON_DEG ALT_KM | --geocentric "
    "LAT_DEG LON_DEG R_KM)\n"
    "                    [--degree 1..13] [--coeffs FILE] [--float]\n"
    "       topspin-igrf --batch [--degree N] [--coeffs FILE] [--float]  (stdin lines "
    "\"DECIMAL_YEAR gd|gc LAT LON ALT_OR_R\")\n"
    "  prints \"X Y Z\" nT (north, east, down); exit 0 ok, 1 refused point, 2 usage or bad file\n";

int main(int argc, char **argv)
{
    point_t p = {0};
    int have_date = 0, have_pos = 0, degree = 0, use_float = 0, batch = 0;
    const char *coeffs = NULL;
    ts_cli_prog = "topspin-igrf";
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            fputs(k_usage, stdout);
            return 0;
        } else if (strcmp(a, "--date") == 0 && i + 1 < argc) {
            if (ts_cli_num("--date", argv[++i], 0.0, 3000.0, "decimal year", &p.year) != 0)
                return 2;
            have_date = 1;
        } else if ((strcmp(a, "--geodetic") == 0 || strcmp(a, "--geocentric") == 0) &&
                   i + 3 < argc) {
            char *txt[4] = {"2000", argv[i + 1], argv[i + 2], argv[i + 3]};
            p.geodetic = strcmp(a, "--geodetic") == 0;
            if (check_point(&p, a, txt) != 0)
                return 2;
            p.lat_deg = strtod(argv[++i], NULL);
            p.lon_deg = strtod(argv[++i], NULL);
            p.alt = strtod(argv[++i], NULL);
            have_pos = 1;
        } else if (strcmp(a, "--degree") == 0 && i + 1 < argc) {
            long d;
            if (ts_cli_int("--degree", argv[++i], 1, TS_IGRF_NMAX, &d) != 0)
                return 2;
            degree = (int)d;
        } else if (strcmp(a, "--coeffs") == 0 && i + 1 < argc) {
            coeffs = argv[++i];
        } else if (strcmp(a, "--float") == 0) {
            use_float = 1;
        } else if (strcmp(a, "--batch") == 0) {
            batch = 1;
        } else {
            fprintf(stderr, "topspin-igrf: bad or incomplete option '%s'\n", a);
            fputs(k_usage, stderr);
            return 2;
        }
    }
    if (coeffs && load_coeffs(coeffs, &g_file) != 0) {
        if (g_load.line > 0)
            fprintf(stderr, "topspin-igrf: %s:%d: bad coefficient file: %s\n", coeffs, g_load.line,
                    g_load.why);
        else
            fprintf(stderr, "topspin-igrf: %s: bad coefficient file: %s\n", coeffs, g_load.why);
        return 2;
    }
    const coeffs_t *c = coeffs ? &g_file : NULL;
    if (batch)
        return run_batch(c, degree, use_float);
    if (!have_date || !have_pos)
        return fail("--date and --geodetic/--geocentric are required", NULL);
    return eval_point(c, &p, degree, use_float);
}
