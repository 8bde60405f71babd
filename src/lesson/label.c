/* label.c - what a run changes, in a few words, from its override lines.
 *
 * A side-by-side slide labels each run with its differences from the
 * lesson ("η = 0" beside "η = 1"). The label is made from the lines the
 * run itself writes, in its own order, so it says what the teacher wrote;
 * the symbols are the paper's and the lessons' (η for the restitution, A for
 * the kick's amplitude, P for the push-off), the units the key table's.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson/lesson.h"

/* The symbol a setting goes by (NULL: its key's name). */
static const struct {
    const char *key, *symbol;
} symbols[] = {
    {"impact.restitution", "\u03b7"},
    {"model.hip_mass", "M"},
    {"model.foot_mass", "m"},
    {"model.leg_length", "l\u2080"},
    {"model.gravity", "g"},
    {"model.slope", "\u03b3"},
    {"actuation.amplitude", "A"},
    {"actuation.omega", "\u03c9"},
    {"pushoff.impulse", "P"},
    {"hip.stiffness", "k"},
    {"hip.rest_angle", "\u03b8\u2080"},
    {"hip.torque", "\u03c4"},
};

static const char *symbol_of(const char *key)
{
    for (size_t i = 0; i < sizeof symbols / sizeof symbols[0]; i++)
        if (!strcmp(symbols[i].key, key))
            return symbols[i].symbol;
    return NULL;
}

/* The unit of KEY from the key table ("" for none). */
static const char *unit_of(const char *key)
{
    size_t n;
    const struct kick_key_doc *d = kick_key_docs(&n);
    const char *dot = strchr(key, '.');
    if (!dot)
        return "";
    size_t ls = (size_t)(dot - key);
    for (size_t i = 0; i < n; i++)
        if (strlen(d[i].section) == ls && !strncmp(d[i].section, key, ls) &&
            !strcmp(d[i].key, dot + 1))
            return d[i].unit ? d[i].unit : "";
    return "";
}

/* The type of "section.key" (-1: none). */
static int key_type(const char *key)
{
    const char *dot = strchr(key, '.');
    if (!dot)
        return -1;
    char section[64];
    snprintf(section, sizeof section, "%.*s", (int)(dot - key), key);
    return kick_key_lookup(section, dot + 1, NULL, 0);
}

/* VALUE with a real minus sign. */
static void value_text(const char *value, char *buf, size_t n)
{
    if (value[0] == '-')
        snprintf(buf, n, "\u2212%s", value + 1);
    else
        snprintf(buf, n, "%s", value);
}

int kick_params_scaled_units(const struct kick_params *p)
{
    const enum kick_render_units u = p->render.units;
    return u == KICK_UNITS_SCALED ||
           (u == KICK_UNITS_AUTO && p->model.gravity == 1 && p->model.leg_length == 1);
}

double kick_params_unit_size(const struct kick_params *p, enum kick_dimension d)
{
    if (!p || !kick_params_scaled_units(p))
        return 1;
    const struct kick_model *m = &p->model;
    double u = 1;
    switch (d) {
    case KICK_DIM_TIME: u = sqrt(m->leg_length / m->gravity); break;
    case KICK_DIM_LENGTH: u = m->leg_length; break;
    case KICK_DIM_SPEED: u = sqrt(m->gravity * m->leg_length); break;
    case KICK_DIM_RATE: u = sqrt(m->gravity / m->leg_length); break;
    case KICK_DIM_ENERGY: u = m->hip_mass * m->gravity * m->leg_length; break;
    case KICK_DIM_IMPULSE: u = m->hip_mass * sqrt(m->gravity * m->leg_length); break;
    case KICK_DIM_TORQUE: u = m->hip_mass * m->gravity * m->leg_length; break;
    }
    return u > 0 && isfinite(u) ? u : 1;
}

const char *kick_params_unit_name(const struct kick_params *p, enum kick_dimension d)
{
    static const char *const si[] = {"s", "m", "m/s", "rad/s", "J", "N s", "N m"};
    static const char *const scaled[] = {"\u221a(l/g)", "l",     "\u221a(g l)", "rad/\u221a(l/g)",
                                         "M g l",        "M \u221a(g l)", "M g l"};
    const unsigned i = (unsigned)d < sizeof si / sizeof si[0] ? (unsigned)d : 0;
    return p && kick_params_scaled_units(p) ? scaled[i] : si[i];
}

/* The units the simulator's sentences give numbers in, each written right
 * after its number and one space (sim/sim.c); a longer name before its
 * prefix. */
static const struct {
    const char *si;
    enum kick_dimension d;
} said_units[] = {
    {"N s", KICK_DIM_IMPULSE},
    {"m/s", KICK_DIM_SPEED},
    {"s", KICK_DIM_TIME},
    {"m", KICK_DIM_LENGTH},
};

static int word_char(char c)
{
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ||
           c == '.';
}

/* Whether a unit's name ends at AFTER, the character after it: at a space,
 * a bracket, the end, or a full stop that ends the sentence ("0.5 s."),
 * not inside a longer word ("s.t", "m/s" for "m"). */
static int unit_ends(const char *after)
{
    if (*after == '.')
        return !word_char(after[1]);
    return !word_char(*after) && *after != '/';
}

/* The number at T in P's units (its unit's size SIZE), written as T wrote it:
 * fixed with as many decimals, else to as many significant digits (at
 * least 3); T's own text where the size is 1. A fixed number that is EXACT
 * rounded is EXACT converted, not its rounding. */
static int say_number(char *out, size_t n, const char *t, size_t len, double size, double exact)
{
    if (size == 1)
        return snprintf(out, n, "%.*s", (int)len, t);
    double v = strtod(t, NULL);
    const char *dot = memchr(t, '.', len);
    if (dot && !memchr(t, 'e', len) && !memchr(t, 'E', len)) {
        const int decimals = (int)(len - (size_t)(dot - t) - 1);
        if (fabs(exact - v) <= 0.5000001 * pow(10, -decimals))
            v = exact; /* T rounded EXACT: its digits are EXACT's */
        return snprintf(out, n, "%.*f", decimals, v / size);
    }
    v /= size;
    int sig = 0;
    for (size_t i = 0; i < len && t[i] != 'e' && t[i] != 'E'; i++)
        sig += t[i] >= '0' && t[i] <= '9' && (sig || t[i] != '0');
    return snprintf(out, n, "%.*g", sig > 3 ? sig : 3, v);
}

/* USED bytes of N after snprintf wrote W more (truncated at N - 1). */
static size_t advance(size_t used, size_t n, int w)
{
    if (w < 0)
        return used;
    return used + (size_t)w < n ? used + (size_t)w : n - 1;
}

void kick_params_say(const struct kick_params *p, const char *text, double t_exact, char *buf,
                     size_t n)
{
    if (!n)
        return;
    if (!p || !kick_params_scaled_units(p)) {
        snprintf(buf, n, "%s", text);
        return;
    }
    size_t used = 0;
    for (const char *c = text; *c && used + 1 < n;) {
        const int starts = (*c >= '0' && *c <= '9') ||
                           ((*c == '-' || *c == '+') && c[1] >= '0' && c[1] <= '9');
        if (starts && (c == text || !word_char(c[-1]))) {
            char *end;
            (void)strtod(c, &end);
            size_t k = 0;
            for (; end[0] == ' ' && k < sizeof said_units / sizeof said_units[0]; k++) {
                const size_t ul = strlen(said_units[k].si);
                if (!strncmp(end + 1, said_units[k].si, ul) && unit_ends(end + 1 + ul))
                    break;
            }
            if (end[0] == ' ' && k < sizeof said_units / sizeof said_units[0]) {
                const enum kick_dimension d = said_units[k].d;
                used = advance(used, n, say_number(buf + used, n - used, c, (size_t)(end - c),
                                                   kick_params_unit_size(p, d),
                                                   d == KICK_DIM_TIME ? t_exact : NAN));
                used = advance(used, n,
                               snprintf(buf + used, n - used, " %s", kick_params_unit_name(p, d)));
                c = end + 1 + strlen(said_units[k].si);
                continue;
            }
            for (; c < end && used + 1 < n; c++) /* a number without a unit */
                buf[used++] = *c;
            continue;
        }
        buf[used++] = *c++;
    }
    buf[used] = '\0';
}

void kick_run_label(const struct kick_run *r, char *buf, size_t n)
{
    if (!n)
        return;
    buf[0] = '\0';
    size_t used = 0;
    for (size_t i = 0; i < r->n_overrides; i++) {
        const struct kick_override *o = &r->overrides[i];
        if (!strncmp(o->key, "render.", 7) || !strncmp(o->key, "solver.", 7))
            continue;
        if (!strncmp(o->key, "events.", 7))
            continue; /* the rules of the run's end, not the walker */
        const char *sym = symbol_of(o->key), *unit = unit_of(o->key);
        const char *dot = strchr(o->key, '.');
        const char *name = sym ? sym : dot ? dot + 1 : o->key;
        char v[96], item[256];
        value_text(o->value, v, sizeof v);
        /* a choice by its key and word ("timing = after": the word alone can
         * read as a run's name) */
        int choice = key_type(o->key) == KICK_KEY_CHOICE;
        snprintf(item, sizeof item, "%s%s = %s%s%s", used ? ", " : "", name, v,
                 !choice && unit[0] ? " " : "", choice ? "" : unit);
        size_t len = strlen(item);
        if (used + len + 1 > n)
            break; /* a label cut between items, never inside one */
        memcpy(buf + used, item, len + 1);
        used += len;
    }
}
