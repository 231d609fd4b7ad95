/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private interface of the vibrogas command-line tool: commands and option tables. */
#ifndef VIBROGAS_CLI_H
#define VIBROGAS_CLI_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* Exit statuses of every command. */
enum { VG_EXIT_OK = 0, VG_EXIT_RUNTIME = 1, VG_EXIT_USAGE = 2, VG_EXIT_SIGNAL = 130 };

/* One line "vibrogas: error: ..." on stderr. */
void cli_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* One line "vibrogas: warning: ..." on stderr. */
void cli_warn(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* Option value types. */
typedef enum cli_opt_type {
    CLI_DOUBLE,  /* double *dest */
    CLI_SIZE,    /* size_t *dest (non-negative integer) */
    CLI_U64,     /* uint64_t *dest (seeds) */
    CLI_STRING,  /* const char **dest (points into argv or config storage) */
    CLI_CHOICE,  /* int *dest: index into choices[] */
    CLI_FLAG,    /* int *dest set to 1 */
    CLI_RANGE,   /* cli_range *dest: "X" or "MIN:MAX:N" (N points, N >= 1) */
    CLI_STEPS,   /* cli_range *dest: "X" or "MIN:MAX:STEP" (step > 0) */
    CLI_GRID     /* size_t dest[2]: "MX:MY" */
} cli_opt_type;

/* Domain of numeric options, checked on the value (and both ends of a range). */
enum {
    CLI_ANY = 0,
    CLI_LO_OPEN = 1,   /* value > lo */
    CLI_LO_CLOSED = 2, /* value >= lo */
    CLI_HI_OPEN = 4,   /* value < hi */
    CLI_HI_CLOSED = 8  /* value <= hi */
};

typedef struct cli_range {
    double min, max; /* equal for a single value */
    double step;     /* CLI_STEPS only */
    size_t n;        /* number of points (1 for a single value) */
} cli_range;

/* The i-th point of a range (i < r->n). */
double cli_range_at(const cli_range *r, size_t i);

typedef struct cli_opt {
    const char *name;            /* long option name without "--" (also the INI key) */
    int short_name;              /* single-letter alias, 0 for none */
    cli_opt_type type;
    void *dest;                  /* where the parsed value goes */
    const char *metavar;         /* e.g. "A" or "MIN:MAX:N"; NULL for flags */
    const char *help;            /* one line */
    unsigned bounds;             /* CLI_LO_* | CLI_HI_* */
    double lo, hi;               /* bounds of the domain */
    const char *const *choices;  /* CLI_CHOICE: NULL-terminated names */
    int seen;                    /* set to 1 by the parser when the option was given */
} cli_opt;

/* Result of cli_parse. */
enum { CLI_PARSE_OK = 0, CLI_PARSE_HELP = 1, CLI_PARSE_ERROR = 2 };

/*
 * Parses argv (argv[0] is the command name) against @p opts with getopt_long
 * semantics (--name VALUE, --name=VALUE, -x VALUE). "--help"/"-h" is built in.
 * Values are checked against their domain; an error prints one line
 * "vibrogas: error: --alpha must be in (0, 1], got 1.5" and returns
 * CLI_PARSE_ERROR. Positional arguments are rejected.
 */
int cli_parse(const char *command, cli_opt *opts, size_t n_opts, int argc, char **argv);

/*
 * Sets one option from its textual value, as cli_parse would (also used by
 * the INI config reader). @p origin names the source in error messages
 * (e.g. "--alpha" or "run.ini:3: alpha"). Returns 0 on success.
 */
int cli_set(cli_opt *opt, const char *value, const char *origin);

/* Finds an option by long name, NULL if absent. */
cli_opt *cli_find(cli_opt *opts, size_t n_opts, const char *name);

/* Prints "usage: vibrogas COMMAND SYNOPSIS", @p about, and the option table. */
void cli_help(FILE *fp, const char *command, const char *synopsis, const char *about,
              const cli_opt *opts, size_t n_opts);

/* Splits a command line into argc/argv for run.json provenance. */
extern int cli_argc;
extern char **cli_argv;

/* Commands: each returns an exit status. argv[0] is the command name. */
int cmd_transport(int argc, char **argv);
int cmd_refstate(int argc, char **argv);
int cmd_marginal(int argc, char **argv);
int cmd_dsmc(int argc, char **argv);
int cmd_md(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_paper(int argc, char **argv);

#endif
