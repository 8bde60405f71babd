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
    }
    return u > 0 && isfinite(u) ? u : 1;
}

const char *kick_params_unit_name(const struct kick_params *p, enum kick_dimension d)
{
    static const char *const si[] = {"s", "m", "m/s", "rad/s", "J"};
    static const char *const scaled[] = {"\u221a(l/g)", "l", "\u221a(g l)", "rad/\u221a(l/g)",
                                         "M g l"};
    const unsigned i = (unsigned)d < sizeof si / sizeof si[0] ? (unsigned)d : 0;
    return p && kick_params_scaled_units(p) ? scaled[i] : si[i];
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
